#!/bin/bash
# A preparation stage that ends at its max time still moving is a failed
# build: the reduced specimen with its deposition cut to 10 ms (the beads
# are still falling) exits 3 naming the stage, its rms speed and the rest
# speed; its end state is kept as phase1_not_at_rest.h5 and no phase1.h5
# is written, so nothing builds on it. With --accept-not-at-rest (every
# stage cut short) it builds, saying so; `torshear run` then refuses to
# twist that specimen (exit 3, before any twist output) unless it is given
# --accept-not-at-rest too.
# usage: specimen_not_at_rest_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
fail=0
case_dir=$(cd "$(dirname "$case_file")" && pwd)
short() { # OUT SED: the case into OUT.prm, its output in OUT, SED applied
  rm -rf "$1"
  sed -e "s|set directory .*|set directory = $1|" -e "$2" \
    -e "s|set lab data *= *|&$case_dir/|" "$case_file" > "$1.prm"
}
phase1='/subsection phase 1/,/end/ { s|set min time = .*|set min time = 5e-3|; s|set max time = .*|set max time = 0.01| }'
short not_at_rest_out "$phase1"
"$exe" specimen not_at_rest_out.prm > not_at_rest.log 2> not_at_rest.err; rc=$?
cat not_at_rest.err
[ $rc -eq 3 ] || { echo "exit $rc, expected 3"; fail=1; }
grep -q "the specimen's phase1 (phase 1: deposition) ended at its max time t = 0.01 s without coming to rest: rms speed .* m/s (at rest below 'specimen/rest speed' = 0.005 m/s)" not_at_rest.err ||
  { echo "the message does not name the stage and its numbers"; fail=1; }
grep -q -- "--accept-not-at-rest" not_at_rest.err || { echo "no remedy named"; fail=1; }
test -s not_at_rest_out/phase1_not_at_rest.h5 || { echo "the end state was not kept"; fail=1; }
test ! -e not_at_rest_out/phase1.h5 || { echo "phase1.h5 written for a moving specimen"; fail=1; }
test ! -e not_at_rest_out/phase2_seating || { echo "a later stage ran"; fail=1; }
grep -q "| phase1 | .* | no |" not_at_rest_out/specimen_report.md || { echo "the report does not show the stage"; fail=1; }

# every stage cut short, accepted explicitly
all="$phase1;"'/subsection seating/,/end/ { s|set min time = .*|set min time = 2e-3|; s|set max time = .*|set max time = 2e-3| };/subsection gluing/,/end/ { s|set min time = .*|set min time = 1e-3|; s|set max time = .*|set max time = 1e-3| };/subsection confinement/,/end/ { s|set min time = .*|set min time = 1e-3|; s|set max time = .*|set max time = 1e-3| }'
short accepted_out "$all"
"$exe" specimen accepted_out.prm --accept-not-at-rest > accepted.log 2> accepted.err; rc=$?
[ $rc -eq 0 ] || { echo "accepted: exit $rc, expected 0"; cat accepted.err; fail=1; }
grep -q "NOT at rest .*(accepted: --accept-not-at-rest)" accepted.log || { echo "the acceptance is not stated"; fail=1; }
test -s accepted_out/phase3.h5 || { echo "no phase3.h5 after acceptance"; fail=1; }
"$exe" run accepted_out.prm > refused.log 2> refused.err; rc=$?
cat refused.err
[ $rc -eq 3 ] || { echo "run: exit $rc, expected 3"; fail=1; }
grep -q "the specimen in accepted_out did not come to rest: its phase1 ended at t = 0.01[0-9]* s with an rms speed of" refused.err ||
  { echo "run's refusal does not name the stage"; fail=1; }
test ! -e accepted_out/twist/series.csv || { echo "run twisted it"; fail=1; }
[ $fail -eq 0 ] && echo "a moving stage fails the build; an accepted one is refused by run"
exit $fail
