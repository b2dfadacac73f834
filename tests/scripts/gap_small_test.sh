#!/bin/bash
# The gap diagnosis on the reduced specimen of the end-to-end test (its
# finished run, run_small_out, is both the screening and the full model):
# three candidates (rolling resistance by DEM runs, apparatus compliance and
# strain radius by the measurement chain), fitted on TS1-100-01 at 0.1 Hz,
# twins planted 0.8 of the way from each baseline to the farther end of
# its range (rolling resistance: a run at mu_r = 0.08 between the computed
# 0 and 0.1; compliance 0.4; strain radius 0.96) with the 1e-2 % amplitude
# held out, five noise draws each. Checks: the report and tables exist; the
# planted rolling resistance and apparatus compliance are found first in a
# majority of the draws (measured, compliance and rolling resistance: 4
# and 5 of 5 on seed 3, 4 and 5 on seed 4, 5 and 5 on seed 5, with the
# twins' floor drawn; seed 3 again with the lab's spread drawn: 4 and 5,
# and with each fit divided by its own floor, the default: 5 and 5; the issue's
# 80 % is the full diagnosis's target, reported in docs/gap_diagnosis.md);
# the null twin reports no gap in any; the full baseline's profiles along
# the height are remade when missing and read into the report.
# usage: gap_small_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
. "$(dirname "$0")/gap_test_common.sh"
gap_case "$case_file" gap_small
rm -rf gap_small_out
gap_three_twins gap_small > gap_small.prm
# the full baseline's own analysis (the main job's profiles and report) is
# made again when its profiles are missing: taken away here, they must come
# back byte for byte, and the gap report must read them
p=run_small_out/twist/profiles.csv
test -s $p || { echo "the fixture has no $p"; exit 1; }
cp $p gap_small_profiles_before.csv && rm $p
"$exe" gap gap_small.prm > gap_small.log 2>&1 || { tail -30 gap_small.log; test -s $p || cp gap_small_profiles_before.csv $p; exit 1; }
test -s $p || { cp gap_small_profiles_before.csv $p; echo "the full baseline's analysis was not made again"; exit 1; }
cmp $p gap_small_profiles_before.csv || { echo "the full baseline's profiles changed"; exit 1; }
grep -q "the full baseline's own report" gap_small.log || { echo "no full-baseline analysis in the log"; exit 1; }
d=gap_small_out
grep -q "^Along the height (full baseline" $d/report.md || { echo "no profile table in the gap report"; exit 1; }
for f in report.md twins.csv confusion.csv identifiability.csv ranking.csv responses.csv noise_floor.csv quality.csv gap_curves.png confusion.png; do
  test -s $d/$f || { echo "missing $d/$f"; exit 1; }
done
# the two DEM runs (mu_r = 0.1 and the twin's 0.08) side by side, each in
# its own process, and both read by the quality gate (three amplitudes)
grep "DEM runs,\|\[pool\]" gap_small.log
grep -q "2 DEM runs, 2 side by side of one thread each" gap_small.log || { echo "runs not side by side"; exit 1; }
test "$(grep -c '\[pool\].*: done in' gap_small.log)" -eq 2 || { echo "a side-by-side run failed"; exit 1; }
grep -q "^Made by torshear .*child process of 1 thread, up to [0-9]* side by side, 1 MPI rank" $d/report.md || { echo "the report does not name the threads and ranks"; exit 1; }
grep -q "## Quality gate on the runs" $d/report.md || { echo "no quality gate table"; exit 1; }
test "$(grep -c '^screening rolling_resistance=' $d/quality.csv)" -eq 6 || { echo "quality.csv lacks the runs"; exit 1; }
cat $d/twins.csv
# five noise draws per twin: the planted effect first in a majority, the
# null twin clean in every draw
awk -F, '$1 ~ /rolling resistance|apparatus compliance/ { n[$1]++; if ($4 == $1) hit[$1]++ }
  $1 ~ /"none"/ { if ($4 !~ /none/) { print "null twin reports", $4; bad = 1 } }
  END { for (k in n) { printf "%s found in %d of %d draws\n", k, hit[k], n[k]
          if (!(hit[k] > 0.5 * n[k])) bad = 1 }
        exit bad }' $d/twins.csv || exit 1
# identifiability: the null case's P(detect) is the false-alarm rate, 5 %
# (the baseline's gap is tested against the noise drawn, the lab's spread,
# below the floor the fits divide by: noise_ratio < 1), every planted case
# is scored against its two rivals
cat $d/identifiability.csv
grep -q "What the data can tell apart" $d/report.md || { echo "no identifiability table"; exit 1; }
grep -q "noise drawn at the lab's spread" $d/report.md || { echo "the report does not say what noise is drawn"; exit 1; }
awk -F, '!/^#/ && NR > 2 { if ($13 <= 0 || $13 >= 1) { print "noise ratio", $13; bad = 1 }
    if ($15 < 0 || $15 > 1) { print "p_fit", $15; bad = 1 }
    if ($1 ~ /"none"/) { if ($6 < 0.049 || $6 > 0.051) { print "null P(detect)", $6; bad = 1 } }
    else { n[$1]++; if ($12 < 0 || $12 > 1) bad = 1 } }
  END { for (k in n) if (n[k] != 2) { print k, "has", n[k], "rivals"; bad = 1 }
        exit bad }' $d/identifiability.csv
