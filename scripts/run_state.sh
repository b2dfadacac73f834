#!/bin/bash
# Carries the resumable state of a long run between machines: the end
# states of finished stages, the running stage's checkpoint and the time
# series (everything `torshear run CASE.prm --resume` reads), without the
# visualisation snapshots.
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
    # a checkpoint being renamed into place is never half-read: the solver
    # writes NAME.tmp and renames it
    tar -C "$dir" --exclude='snapshot_*.h5' --exclude='snapshots.xmf' \
        --exclude='*.tmp' -cJf "$tmp" .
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
