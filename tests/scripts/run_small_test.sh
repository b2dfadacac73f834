#!/bin/bash
# The whole pipeline on the reduced specimen: torshear run builds the
# specimen, twists it at three amplitudes (two cycles each), analyses the
# loops and writes the report. Physical sanity: G > 0 at every amplitude and
# the smallest-amplitude G inside [G_smooth / 2, 2 G_rough] of effective
# medium theory (emt.csv), D >= 0, G decreasing with amplitude within 15 %
# (noise of a 300-bead specimen), the report and figures present.
# usage: run_small_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
rm -rf run_small_out
sed -e 's|set directory .*|set directory = run_small_out|' \
    -e "s|set lab data .*|set lab data = $(dirname "$case_file")/../../data/lab/lab_tests.csv|" \
    "$case_file" > run_small.prm
"$exe" run run_small.prm > run_small.log 2>&1 || { tail -30 run_small.log; exit 1; }
d=run_small_out/twist
for f in report.md results.csv comparison.csv curves.png loops.png profiles.png series.csv emt.csv; do
  test -s $d/$f || { echo "missing $d/$f"; exit 1; }
done
cat $d/results.csv
awk -F, 'FNR == 1 && FILENAME ~ /emt/ { next }
  FILENAME ~ /emt/ && $1 !~ /^#|^phi/ { gs = $4; gr = $5; next }
  FILENAME ~ /results/ && $1 !~ /^#|^amplitude/ {
    n++; g[n] = $3; dd[n] = $4 }
  END {
    ok = 1
    for (k = 1; k <= n; k++) {
      if (!(g[k] > 0)) { print "G not positive at amplitude", k; ok = 0 }
      if (!(dd[k] >= 0)) { print "D negative at amplitude", k; ok = 0 }
      if (!(dd[k] < 100)) { print "D of", dd[k], "% at amplitude", k, "is not a loop"; ok = 0 }
      if (k > 1 && g[k] > 1.15 * g[k - 1]) { print "G rises at amplitude", k; ok = 0 }
    }
    if (!(g[1] >= 0.5 * gs && g[1] <= 2 * gr)) {
      print "G0", g[1], "outside [", 0.5 * gs, ",", 2 * gr, "]"; ok = 0 }
    print "G0", g[1], "EMT smooth", gs, "rough", gr
    exit !ok }' $d/emt.csv $d/results.csv
