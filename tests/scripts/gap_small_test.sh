#!/bin/bash
# The gap diagnosis on the reduced specimen of the end-to-end test (its
# finished run, run_small_out, is both the screening and the full model):
# three candidates (contact damping by DEM runs, apparatus compliance and
# strain radius by the measurement chain), fitted on TS1-100-01 at 0.1 Hz,
# twins with the 1e-2 % amplitude held out. Checks: the report and tables
# exist; the planted contact damping is found first; the null twin reports
# no gap; the contact-damping signature (at e = 0.95 D at the smallest
# amplitude, where the dashpot dominates, at least 20 % lower; G there
# within 15 %; measured: D 23.8 -> 7.0 %, G -7.5 %; at 1e-2 % and 4e-2 %
# friction dominates and D moved by less than 2 points).
# usage: gap_small_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
data=$(cd "$(dirname "$case_file")" && pwd)
test -s run_small_out/twist.h5 || { echo "run_small_out has no finished twist (fixture cli_run_small_pipeline)"; exit 1; }
sed -e 's|set directory .*|set directory = run_small_out|' \
    -e "s|set lab data .*|set lab data = $data/../../data/lab/lab_tests.csv|" \
    "$case_file" > gap_small_case.prm
rm -rf gap_small_out
cat > gap_small.prm <<PRM
subsection gap diagnosis
  set screening case = gap_small_case.prm
  set full case      = gap_small_case.prm
  set lab data       = $data/../../data/lab/lab_tests.csv
  set fit tests      = TS1-100-01@0.1
  set held-out tests = TS1-100-01@0.5
  set held-out cases =
  set candidates     = contact damping, apparatus compliance, strain radius
  set twin held-out amplitudes = 1e-2
  set confirm on full specimen = 0
  set output directory = gap_small_out
  subsection contact damping
    set range       = 0.2, 0.95
    set grid points = 1
  end
end
PRM
"$exe" gap gap_small.prm > gap_small.log 2>&1 || { tail -30 gap_small.log; exit 1; }
d=gap_small_out
for f in report.md twins.csv confusion.csv ranking.csv responses.csv noise_floor.csv gap_curves.png confusion.png; do
  test -s $d/$f || { echo "missing $d/$f"; exit 1; }
done
cat $d/twins.csv
awk -F, '$1 ~ /contact damping/ { if ($3 !~ /contact damping/) { print "planted contact damping not found:", $3; bad = 1 } }
  $1 ~ /"none"/ { if ($3 !~ /none/) { print "null twin reports", $3; bad = 1 } }
  END { exit bad }' $d/twins.csv || exit 1
# the signature: screening responses of contact damping at 0.2 and 0.95
awk -F, '$1 == "screening" && $2 ~ /contact damping/ {
    if ($3 + 0 < 0.3) { g0[$4] = $6; d0[$4] = $7 } else { g1[$4] = $6; d1[$4] = $7 } }
  END { bad = 0
    for (i in d0)
      printf "amplitude %d: D %.2f -> %.2f %%, G %.4g -> %.4g Pa\n", i, d0[i], d1[i], g0[i], g1[i]
    if (!(d1[0] < 0.8 * d0[0])) { print "D at the smallest amplitude not 20 % lower at e = 0.95"; bad = 1 }
    if (!(g1[0] > 0.85 * g0[0] && g1[0] < 1.15 * g0[0])) { print "small-strain G moved by more than 15 %"; bad = 1 }
    exit bad }' $d/responses.csv
