#!/bin/bash
# torshear curves: the shipped lab example end to end (tables and plots).
# usage: curves_example_test.sh TORSHEAR SOURCE_DIR
set -u
exe=$1; src=$2
sed -e "s|= ../data|= $src/data|" \
    -e "s|curves_data/|$src/examples/curves_data/|g" \
    -e 's|docs/figures/lab_curves|curves_out|' "$src/examples/lab_curves.prm" > lab_curves.prm
rm -rf curves_out
"$exe" curves lab_curves.prm || exit 1
for f in fits.md curves_TS1-100-01.png curves_TS2-100-01.svg loops.png; do
  test -s curves_out/$f || { echo "missing curves_out/$f"; exit 1; }
done
grep -q darendeli curves_out/fits.csv
