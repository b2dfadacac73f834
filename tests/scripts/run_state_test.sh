#!/bin/bash
# A run's resumable state carried to another directory: a run killed after
# its first checkpoint is packed with scripts/run_state.sh, unpacked
# elsewhere and restarted there; it ends byte-identical (final state and
# time series) to an uninterrupted run. Unpacking onto an existing
# directory is refused with exit 2 and leaves it untouched.
# usage: run_state_test.sh TORSHEAR CASE.prm RUN_STATE_SH
set -u
exe=$1; case_file=$2; state=$3
rm -rf state_full state_killed state_moved state.tar.xz
for d in full killed moved; do
  sed "s|^    set interval .*|&\n    set directory = state_$d|" "$case_file" > state_$d.prm
done
"$exe" dem state_full.prm > /dev/null || exit 1
"$exe" dem state_killed.prm > state_killed.log 2>&1 & pid=$!
for i in $(seq 1 600); do [ -f state_killed/checkpoint.h5 ] && break; sleep 0.1; done
sleep 0.5; kill -9 $pid; wait $pid 2>/dev/null
test -f state_killed/checkpoint.h5 || { echo "no checkpoint written"; exit 1; }
test ! -f state_killed/final_state.csv || { echo "run ended before the kill"; exit 1; }
bash "$state" pack state_killed state.tar.xz || exit 1
bash "$state" unpack state.tar.xz state_moved || exit 1
rm -rf state_killed
"$exe" dem state_moved.prm --restart state_moved/checkpoint.h5 > state_moved.log 2>&1 || { tail state_moved.log; exit 1; }
grep restarted state_moved.log > /dev/null || { echo "not restarted"; exit 1; }
for f in final_state.csv energies.csv particle_0.csv; do
  cmp state_full/$f state_moved/$f || exit 1
done
# refused onto an existing directory, which keeps its contents
before=$(ls state_moved | wc -l)
bash "$state" unpack state.tar.xz state_moved 2> state_err.txt; status=$?
cat state_err.txt
test $status -eq 2 && grep -q "exists" state_err.txt && test "$(ls state_moved | wc -l)" -eq "$before"
