#!/bin/bash
# The gap diagnosis on the reduced specimen of the end-to-end test (its
# finished run, run_small_out, is both the screening and the full model):
# three candidates (rolling resistance by DEM runs, apparatus compliance and
# strain radius by the measurement chain), fitted on TS1-100-01 at 0.1 Hz,
# twins planted at 0.8 of each range (rolling resistance: a run at
# mu_r = 0.08 between the computed 0 and 0.1) with the 1e-2 % amplitude
# held out, five noise draws each. Checks: the report and tables exist; the
# planted rolling resistance and apparatus compliance are found first in a
# majority of the draws (measured: 4 and 3 of 5; the issue's 80 % is the
# full diagnosis's target, reported in docs/gap_diagnosis.md); the null
# twin reports no gap in any.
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
  set candidates     = rolling resistance, apparatus compliance, strain radius
  set twin planted fraction    = 0.8
  set twin held-out amplitudes = 1e-2
  set confirm on full specimen = 0
  # the case's own rest before the first amplitude (10 ms): runs with a
  # changed law differ from the baseline only by the law
  set effect settle time = 0.01
  set output directory = gap_small_out
  subsection rolling resistance
    set range       = 0, 0.1
    set grid points = 1
  end
  subsection apparatus compliance
    set range       = 0, 0.5
  end
end
PRM
"$exe" gap gap_small.prm > gap_small.log 2>&1 || { tail -30 gap_small.log; exit 1; }
d=gap_small_out
for f in report.md twins.csv confusion.csv ranking.csv responses.csv noise_floor.csv gap_curves.png confusion.png; do
  test -s $d/$f || { echo "missing $d/$f"; exit 1; }
done
cat $d/twins.csv
# five noise draws per twin: the planted effect first in a majority, the
# null twin clean in every draw
awk -F, '$1 ~ /rolling resistance|apparatus compliance/ { n[$1]++; if ($4 == $1) hit[$1]++ }
  $1 ~ /"none"/ { if ($4 !~ /none/) { print "null twin reports", $4; bad = 1 } }
  END { for (k in n) { printf "%s found in %d of %d draws\n", k, hit[k], n[k]
          if (!(hit[k] > 0.5 * n[k])) bad = 1 }
        exit bad }' $d/twins.csv
