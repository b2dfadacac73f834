#!/bin/bash
# A cached state is reused only when it was made from the same inputs. On
# the reduced pipeline's finished run (run_small_out): the same case with
# another confining pressure is refused by `torshear run` (exit 2, naming
# the entry with its cached and requested values) and by `torshear
# specimen --resume`; with another cycle count, `torshear run --analyse` is
# refused (the twist was made with 2); `--rebuild` with --analyse is a usage
# error. Nothing in the run's directory changes. (The earlier build twisted
# the 100 kPa specimen as if it were built at 150 kPa, exit 0.)
# usage: stale_cache_test.sh TORSHEAR
set -u
exe=$1
test -s run_small.prm -a -s run_small_out/phase3.h5 || {
  echo "the fixture run_small_out is missing"; exit 1; }
fingerprint() { (cd run_small_out && find . -type f -exec md5sum {} + | sort); }
before=$(fingerprint)
fail=0
expect_refusal() { # NAME PATTERN COMMAND...
  local name=$1 pattern=$2; shift 2
  "$@" > $name.log 2>&1; local rc=$?
  if [ $rc -ne 2 ]; then echo "$name: exit $rc, expected 2"; fail=1; fi
  if ! grep -q -- "$pattern" $name.log; then
    echo "$name: the message does not name '$pattern':"; cat $name.log; fail=1
  fi
}
sed -e 's|set confining pressure .*|set confining pressure  = 150e3|' \
  run_small.prm > stale_pressure.prm
sed -e 's|set cycles .*|set cycles           = 3|' \
  run_small.prm > stale_cycles.prm
expect_refusal stale_run "specimen/confining pressure: 100000 -> 150000" \
  "$exe" run stale_pressure.prm
expect_refusal stale_specimen "specimen/confining pressure: 100000 -> 150000" \
  "$exe" specimen stale_pressure.prm --resume
expect_refusal stale_analyse "torsional test/cycles: 2 -> 3" \
  "$exe" run stale_cycles.prm --analyse
expect_refusal rebuild_analyse "excludes" \
  "$exe" run stale_pressure.prm --rebuild --analyse
after=$(fingerprint)
if [ "$before" != "$after" ]; then
  echo "files of run_small_out changed:"
  diff <(echo "$before") <(echo "$after") | head; fail=1
fi
[ $fail -eq 0 ] && echo "stale caches refused, nothing written"
exit $fail
