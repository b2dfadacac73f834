#!/bin/bash
# The watchdogs stop a `torshear dem` run with exit 3 and a diagnosis (the
# particle's id, position and velocity, the time and step, the likely
# cause) and keep the state of that moment for ParaView: an overlap above
# 'dem/watchdog/overlap limit', a particle leaving 'dem/watchdog/domain
# min/max'. (Non-finite states: the unit test Watchdog.NonFiniteVelocity.)
# usage: watchdog_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
fail=0
trip() { # NAME PATTERN SED LINES...: SED edits the case, LINES the watchdog
  local name=$1 pattern=$2 edit=$3; shift 3
  rm -rf "$name"
  sed -e "s|^    set interval .*|&\n    set directory = $name|" -e "$edit" "$case_file" |
    sed "s|^subsection dem$|&\n  subsection watchdog\n$(printf '    %s\\n' "$@")  end|" > "$name.prm"
  "$exe" dem "$name.prm" > "$name.log" 2> "$name.err"; local rc=$?
  cat "$name.err"
  [ $rc -eq 3 ] || { echo "$name: exit $rc, expected 3"; fail=1; }
  for p in "$pattern" "particle [0-9]* at (" "at t = .* s (step [0-9]*)" "Likely cause"; do
    grep -q -- "$p" "$name.err" || { echo "$name: the message lacks '$p'"; fail=1; }
  done
  for f in watchdog/checkpoint.h5 watchdog/snapshots.xmf watchdog/snapshot_00000.h5; do
    test -s "$name/$f" || { echo "$name: no $f"; fail=1; }
  done
}
# the first wall contacts of the settling beads exceed a tiny limit
trip watchdog_overlap "overlap .* x the smaller radius (limit 1e-06" "" \
  "set overlap limit = 1e-6"
# no mould and a sideways gravity of 1000 m/s^2: the beads leave x < 0.03 m
trip watchdog_domain "left the domain" \
  "s|set number of cylinders = 1|set number of cylinders = 0|;s|^    set threads .*|&\n    set gravity = 1000, 0, -9.81|" \
  "set domain max = 0.03, 1, 1"
[ $fail -eq 0 ] && echo "both watchdogs stopped the run with a diagnosis and its state"
exit $fail
