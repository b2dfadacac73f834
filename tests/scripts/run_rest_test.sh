#!/bin/bash
# The rest stage before the test ('rest max time', 'rest drift tolerance';
# docs/theory/torsion_test.md) on the reduced specimen of the pipeline test:
#  1. a tolerance no creep reaches (1000 x the top twist): the rest ends at
#     its first window, and the twist starts from the rested state;
#  2. a tolerance no specimen meets (1e-6): the rest runs to its max time
#     (three windows), every window's drift above its limit, and the
#     report says the specimen was not at rest;
#  3. a max time shorter than one window, or a strip outlier cut below 2:
#     exit 2 naming the parameter, its value and the allowed range, nothing
#     of case 2 lost.
# Case 1 cuts the strips' outliers (3 scaled MADs): the twist writes the
# uncut twists beside, row for row.
# usage: run_rest_test.sh TORSHEAR CASE.prm  (after cli_run_small_pipeline)
set -u
exe=$1; case_file=$2
test -s run_small_out/phase3.h5 || { echo "run_small_out/phase3.h5 missing"; exit 1; }
make_case() { # output directory, tolerance, max time[, another entry]
  sed -e "s|set directory .*|set directory = $1|" \
      -e "s|set lab data .*|set lab data = $(dirname "$case_file")/../../data/lab/lab_tests.csv|" \
      -e "s|set amplitudes .*|set amplitudes = 1e-3\n  set specimen from = run_small_out\n  set rest drift tolerance = $2\n  set rest max time = $3\n  ${4:-}|" \
      -e "s|set cycles .*|set cycles = 1|" \
      -e "s|set conditioning cycles .*|set conditioning cycles = 0|" \
      -e "s|set settle time .*|set settle time = 0.002|" \
      "$case_file" > "$1.prm"
}
# the first amplitude's period (the rest's window), from a run's log
period() { awk '/amplitude \[%\]  theta0/ { getline; print $3; exit }' "$1"; }

rm -rf rest_easy_out rest_hard_out
make_case rest_easy_out 1000 0.02 "set strip outlier cut = 3"
"$exe" run rest_easy_out.prm > rest_easy.log 2>&1 || { tail -30 rest_easy.log; exit 1; }
n_cut=$(grep -vc '^#\|^time' rest_easy_out/twist/strip_twist.csv)
n_all=$(grep -vc '^#\|^time' rest_easy_out/twist/strip_twist_all.csv 2>/dev/null || echo 0)
test "$n_cut" -gt 10 && test "$n_cut" -eq "$n_all" ||
  { echo "strip_twist.csv $n_cut rows, strip_twist_all.csv $n_all"; exit 1; }
grep -q 'MAD from the strip' rest_easy_out/twist/strip_twist.csv || { echo "strip_twist.csv does not state the cut"; exit 1; }
csv=rest_easy_out/rest/rest.csv
test -s rest_easy_out/rest.h5 || { echo "no rest.h5"; exit 1; }
test -s rest_easy_out/twist/report.md || { echo "no report"; exit 1; }
n=$(grep -vc '^#\|^time' $csv)
test "$n" -eq 1 || { echo "easy rest: $n windows, expected 1"; cat $csv; exit 1; }
grep -q 'at rest\.' rest_easy_out/twist/report.md || { echo "report lacks the rest"; exit 1; }
# the strips within the window, every record interval
rows=$(grep -vc '^#\|^time' rest_easy_out/rest/strip_twist.csv)
test "$rows" -ge 10 || { echo "rest/strip_twist.csv has $rows rows"; exit 1; }
# the twist starts where the rest ended: its first row at the rest's end
t_rest=$(awk -F, '!/^#|^time/ { t = $1 } END { print t }' $csv)
t_twist=$(awk -F, '!/^#|^time/ { print $1; exit }' rest_easy_out/twist/series.csv)
awk -v a="$t_rest" -v b="$t_twist" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 1e-6) }' ||
  { echo "twist starts at $t_twist, rest ended at $t_rest"; exit 1; }

w=$(period rest_easy.log)
max=$(awk -v w="$w" 'BEGIN { printf "%.6g", 3.0 * w }')
make_case rest_hard_out 1e-6 "$max"
"$exe" run rest_hard_out.prm > rest_hard.log 2>&1 || { tail -30 rest_hard.log; exit 1; }
csv=rest_hard_out/rest/rest.csv
awk -F, '!/^#|^time/ { n++; if (!($2 > $3)) bad++ }
  END { if (n < 2 || bad > 0) { print "hard rest:", n, "windows,", bad, "below the limit"; exit 1 } }' $csv ||
  { cat $csv; exit 1; }
grep -q 'NOT at rest' rest_hard_out/twist/report.md || { echo "report does not say not at rest"; exit 1; }
cp rest_hard_out/twist/report.md report_before.md

# bad input: exit 2, the message names the parameter and its range, the
# report and rest.h5 of case 2 are untouched
refused() { # max time, another entry, log name, message pattern
  make_case rest_hard_out 1e-6 "$1" "$2"
  "$exe" run rest_hard_out.prm > "$3.log" 2> "$3.err"; status=$?
  cat "$3.err"
  test $status -eq 2 || { echo "$3: exit $status, expected 2"; exit 1; }
  grep -q "$4" "$3.err" || { echo "$3: message does not name the parameter and range"; exit 1; }
  cmp -s report_before.md rest_hard_out/twist/report.md || { echo "$3: the bad input changed the report"; exit 1; }
  test -s rest_hard_out/rest.h5 || { echo "$3: the bad input removed rest.h5"; exit 1; }
}
short=$(awk -v w="$w" 'BEGIN { printf "%.6g", 0.5 * w }')
refused "$short" "" rest_short "'torsional test/rest max time' = .*allowed 0 (no rest) or \["
refused "$max" "set strip outlier cut = 1" rest_cut \
  "'torsional test/strip outlier cut' = 1: allowed 0 (every grain) or \[2, 100\]"
echo "rest stage: easy 1 window, hard $(grep -vc '^#\|^time' $csv) windows, bad input refused"
