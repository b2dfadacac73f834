#!/bin/bash
# The gap diagnosis's twins at a second confining pressure on the reduced
# specimen of the end-to-end test ('twin confinements = 50'): the specimen
# built and confined again at 50 kPa, its rolling-resistance responses and
# the planted truths run there beside the 100 kPa ones (side by side), and
# each twin fitted on both confinements. Checks: every run is made and read
# by the quality gate; every identifiability row counts the fitting
# residuals of both confinements (the rolling resistance's and the null
# case's: twice the one-confinement count, ln G0, one shape point and two D
# points per confinement, 1e-2 % held out; an effect that moves the strain
# axis covers fewer of its truth's points); the report names the
# confinements; the null twin reports no gap; the planted compliance and
# rolling resistance are named first in a majority of the five draws. (The
# 80 % target is the full diagnosis's:
# docs/gap_diagnosis.md.)
# usage: gap_confinements_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
. "$(dirname "$0")/gap_test_common.sh"
gap_case "$case_file" gap_conf
rm -rf gap_conf_out
gap_three_twins gap_conf '  set twin confinements = 50' > gap_conf.prm
"$exe" gap gap_conf.prm > gap_conf.log 2>&1 || { tail -30 gap_conf.log; exit 1; }
d=gap_conf_out
for f in report.md twins.csv identifiability.csv quality.csv; do
  test -s $d/$f || { echo "missing $d/$f"; exit 1; }
done
# 100 kPa: mu_r = 0.1 and the twin's 0.08; 50 kPa: the baseline, then the same two
grep "DEM runs,\|\[pool\]" gap_conf.log
grep -q "5 DEM runs, 2 side by side of one thread each" gap_conf.log || { echo "runs not side by side"; exit 1; }
test "$(grep -c '\[pool\].*: done in' gap_conf.log)" -eq 5 || { echo "a side-by-side run failed"; exit 1; }
test -s $d/screening_50kPa_runs/baseline/twist.h5 || { echo "no 50 kPa baseline"; exit 1; }
test "$(grep -c '^screening 50kPa rolling_resistance=' $d/quality.csv)" -eq 6 || { echo "quality.csv lacks the 50 kPa runs"; exit 1; }
grep -q "fitting data at the screening case's own confinement and at 50kPa" $d/report.md || { echo "the report does not name the confinements"; exit 1; }
cat $d/identifiability.csv
awk -F, '!/^#/ && NR > 2 && $1 ~ /rolling resistance|"none"/ { if ($3 != 8) { print $1, "counts", $3, "residuals, not 8"; bad = 1 } }
  END { exit bad }' $d/identifiability.csv || exit 1
cat $d/twins.csv
awk -F, '$1 ~ /rolling resistance|apparatus compliance/ { n[$1]++; if ($4 == $1) hit[$1]++ }
  $1 ~ /"none"/ { if ($4 !~ /none/) { print "null twin reports", $4; bad = 1 } }
  END { for (k in n) { printf "%s found in %d of %d draws\n", k, hit[k], n[k]
          if (!(hit[k] > 0.5 * n[k])) bad = 1 }
        exit bad }' $d/twins.csv
