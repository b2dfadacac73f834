#!/bin/bash
# The reduced pipeline (specimen phases and twist) killed with SIGKILL at
# five moments drawn from a fixed seed, plus once while a checkpoint is
# being written, and resumed with `torshear run --resume` after each kill,
# ends with series and tables byte for byte those of the uninterrupted run
# (the fixture run_small_out). A checkpoint is written to NAME.tmp and
# renamed, so a kill inside the write leaves the previous one usable.
# usage: kill_resume_test.sh TORSHEAR [SEED]
set -u
exe=$1; seed=${2:-7}
test -s run_small.prm -a -s run_small_out/twist/series.csv || {
  echo "the fixture run_small_out is missing"; exit 1; }
out=killed_out
rm -rf $out killed_*.log
sed -e "s|set directory .*|set directory = $out|" run_small.prm > killed.prm
RANDOM=$seed
# the uninterrupted run takes about 120 s here: moments in [3, 30] s of
# each attempt's own wall-clock (about 10 s of it is start-up)
kills=0; write_kills=0; attempt=0
run_once() { # MODE: random SECONDS | write
  "$exe" run killed.prm --resume >> killed_run.log 2>&1 & local pid=$!
  if [ "$1" = random ]; then
    local t=$2 waited=0
    while kill -0 $pid 2> /dev/null && [ $waited -lt $((t * 10)) ]; do
      sleep 0.1; waited=$((waited + 1)); done
  else # inside a checkpoint write: as soon as a .tmp file appears
    local n=0
    while kill -0 $pid 2> /dev/null && [ $n -lt 200000 ]; do
      if compgen -G "$out/*/*.tmp" > /dev/null || compgen -G "$out/*.tmp" > /dev/null; then
        kill -KILL $pid 2> /dev/null && write_kills=$((write_kills + 1))
        wait $pid 2> /dev/null
        return

      fi
      n=$((n + 1))
    done
  fi
  if kill -KILL $pid 2> /dev/null; then kills=$((kills + 1)); fi
  wait $pid 2> /dev/null
}
for k in 1 2 3 4 5; do
  t=$((3 + RANDOM % 28))
  echo "attempt $k: SIGKILL after $t s" >> killed_run.log
  run_once random $t
done
echo "attempt 6: SIGKILL inside a checkpoint write" >> killed_run.log
run_once write
# to the end
"$exe" run killed.prm --resume >> killed_run.log 2>&1 || {
  echo "the final resume failed:"; tail -20 killed_run.log; exit 1; }
echo "$kills random kills landed, $write_kills inside a checkpoint write"
fail=0
for f in twist/series.csv twist/results.csv twist/comparison.csv \
  twist/profiles.csv twist/plane_torque.csv twist/strip_twist.csv \
  twist/energies.csv twist/final_state.csv twist/snapshots.xmf \
  phase1/strips.csv phase2_seating/strips.csv phase2/strips.csv \
  phase3/strips.csv phase1/energies.csv phase3/energies.csv \
  phase3/final_state.csv phase3/snapshots.xmf; do
  if ! cmp -s run_small_out/$f $out/$f; then echo "differs: $f"; fail=1; fi
done
[ $kills -ge 3 ] || { echo "fewer than 3 kills landed during the run"; fail=1; }
[ $fail -eq 0 ] && echo "killed and resumed: every compared file identical"
exit $fail
