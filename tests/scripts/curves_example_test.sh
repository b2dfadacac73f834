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
# the G2 damping floor D_min ends on its bound 0: flagged, no standard error
# (a linearised +- there would be the bound's, not the data's)
grep -q '^TS2-100-01,hardin_drnevich,"D_min \[%\]",0,nan,1,' curves_out/fits.csv ||
  { echo "D_min at its bound is not flagged in fits.csv"; exit 1; }
grep -q 'D_min \[%\] = 0 (at its bound)' curves_out/fits.md ||
  { echo "fits.md does not say D_min is at its bound"; exit 1; }
