#!/bin/bash
# A `torshear dem` run stopped by a signal after its first periodic
# checkpoint and restarted from its checkpoint ends byte-identical (final
# state, energies, the traced particle) to an uninterrupted run, with the
# same snapshots: the restart continues their numbering and snapshots.xmf
# (the earlier build started again at snapshot_00000, overwriting them).
#   KILL: the run dies; the restart starts from the last periodic checkpoint.
#   TERM: the run writes a checkpoint at the step it is in, says so and
#         exits with status 143; the restart starts from there.
# usage: restart_after_signal_test.sh TORSHEAR CASE.prm KILL|TERM
set -u
exe=$1; case_file=$2; sig=$3
full=${sig,,}_full; cut=${sig,,}_cut
rm -rf "$full" "$cut"
for run in "$full" "$cut"; do
  sed "s|^    set interval .*|&\n    set directory = $run\n    set snapshot interval = 4e-3|" \
    "$case_file" > "$run.prm"
done
"$exe" dem "$full.prm" > /dev/null || exit 1
"$exe" dem "$cut.prm" > "$cut.log" 2> "$cut.err" & pid=$!
for i in $(seq 1 600); do [ -f "$cut/checkpoint.h5" ] && break; sleep 0.1; done
sleep 0.5; kill -"$sig" $pid; wait $pid; status=$?
cat "$cut.err"
test -f "$cut/checkpoint.h5" || { echo "no checkpoint written"; exit 1; }
test ! -f "$cut/final_state.csv" || { echo "run ended before the signal"; exit 1; }
if [ "$sig" = TERM ]; then
  test $status -eq 143 || { echo "exit status $status, not 143"; exit 1; }
  grep -q "stopped by signal 15" "$cut.err" || { echo "no stop message"; exit 1; }
fi
"$exe" dem "$cut.prm" --restart "$cut/checkpoint.h5" | grep restarted || exit 1
cmp "$full/final_state.csv" "$cut/final_state.csv" &&
  cmp "$full/energies.csv" "$cut/energies.csv" &&
  cmp "$full/particle_0.csv" "$cut/particle_0.csv" || exit 1
# the same snapshot files and index (the HDF5 files hold object times, so
# their bytes are not compared; the index holds every time and count)
diff <(cd "$full" && ls snapshot_*.h5) <(cd "$cut" && ls snapshot_*.h5) ||
  { echo "the snapshot files differ"; exit 1; }
test "$(ls "$full"/snapshot_*.h5 | wc -l)" -ge 5 || { echo "too few snapshots"; exit 1; }
cmp "$full/snapshots.xmf" "$cut/snapshots.xmf"
