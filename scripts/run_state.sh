#!/bin/bash
# Carries the resumable state of a long run between machines: the end
# state of the last finished stage (STAGE.h5 beside STAGE/), of the
# specimen (phase3.h5, which every test on it reads) and of the rest before
# the test (rest.h5, the twist's start and schedule), the running
# stage's checkpoint and the time series and tables (everything `torshear
# run CASE.prm --resume` and its report read), without the visualisation
# snapshots, the older end states and the finished stages' running
# checkpoints and final_state.csv (those stay in OUTPUT_DIR).
#
#   scripts/run_state.sh pack   OUTPUT_DIR ARCHIVE.tar.xz
#   scripts/run_state.sh unpack ARCHIVE.tar.xz OUTPUT_DIR
#
# then `torshear run CASE.prm --resume` with the case's output directory =
# OUTPUT_DIR continues where the packed run stopped (the checkpoint checks
# that it belongs to the case: format, materials, walls, groups, time step).
# unpack refuses to write into an OUTPUT_DIR that already exists.
set -euo pipefail
usage="usage: $0 pack OUTPUT_DIR ARCHIVE.tar.xz | unpack ARCHIVE.tar.xz OUTPUT_DIR"
[ $# -eq 3 ] || { echo "$usage" >&2; exit 2; }
case "$1" in
  pack)
    dir=$2; archive=$3
    [ -d "$dir" ] || { echo "run_state: output directory '$dir' does not exist" >&2; exit 2; }
    tmp="$archive.tmp"
    # --resume starts after the last finished stage (STAGE.h5 beside
    # STAGE/) and reads its end state; the twist (and every test on this
    # specimen, 'specimen from') also reads the specimen's, phase3.h5, and
    # a twist after a rest stage the rested state, rest.h5 (its schedule
    # starts at the rest's end: without it a resume would rest again).
    # Finished stages need neither their running checkpoint nor their
    # final_state.csv, and the other end states are not read (they are
    # kept in OUTPUT_DIR, only not carried). The last stage is found by the
    # stages' order, not by file times: reading a state opens it read-write
    # (deal.II's HDF5 files) and changes its modification time.
    order=(phase1 phase2_seating phase2 phase3 rest twist)
    skip=()
    last=""
    for s in "${order[@]}"; do
      [ -f "$dir/$s.h5" ] && [ -d "$dir/$s" ] && last=$s
    done
    for e in "$dir"/*.h5; do
      [ -f "$e" ] && [ -d "${e%.h5}" ] || continue
      s=$(basename "$e" .h5)
      skip+=(--exclude="./$s/checkpoint.h5" --exclude="./$s/final_state.csv")
      known=false
      for o in "${order[@]}"; do [ "$o" = "$s" ] && known=true; done
      # an unknown stage is carried (nothing known about who reads it)
      if $known && [ "$s" != "$last" ] && [ "$s" != phase3 ] && [ "$s" != rest ]; then
        skip+=(--exclude="./$s.h5")
      fi
    done
    # a checkpoint being renamed into place is never half-read: the solver
    # writes NAME.tmp (the rest's state rest.h5.part) and renames it
    tar -C "$dir" --exclude='snapshot_*.h5' --exclude='snapshots.xmf' \
        --exclude='*.tmp' --exclude='*.part' "${skip[@]}" -cJf "$tmp" .
    mv "$tmp" "$archive"
    echo "packed $dir into $archive ($(du -h "$archive" | cut -f1))"
    ;;
  unpack)
    archive=$2; dir=$3
    [ -f "$archive" ] || { echo "run_state: archive '$archive' does not exist" >&2; exit 2; }
    [ ! -e "$dir" ] || { echo "run_state: '$dir' exists; move it away first (nothing was written)" >&2; exit 2; }
    mkdir -p "$dir.unpacking"
    tar -C "$dir.unpacking" -xJf "$archive"
    mv "$dir.unpacking" "$dir"
    echo "unpacked $archive into $dir"
    ;;
  *)
    echo "$usage" >&2; exit 2 ;;
esac
