#!/bin/bash
# A twin confinement whose specimen does not come to rest stops the gap
# diagnosis: the reduced specimen's preparation cut to 1 ms of membrane
# confinement, so the specimen built at 50 kPa is still moving; the 100 kPa
# runs twist the fixture's specimen (built with 20 ms) through 'specimen
# from', the explicit reuse of a specimen made from other inputs. Checks: exit 2 with the entry,
# the value and the stage's rms speed; no run twists that specimen; the
# 100 kPa runs made beside it are kept.
# usage: gap_confinement_rest_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
. "$(dirname "$0")/gap_test_common.sh"
gap_case "$case_file" gap_rest
sed -i -e '/subsection phase 3/,$ s|^\( *set min time\) = 8e-3|\1 = 1e-3|' -e '/subsection phase 3/,$ s|^\( *set max time\) = 0.02$|\1 = 1e-3|' gap_rest_case.prm
grep -q "set max time = 1e-3" gap_rest_case.prm || { echo "the confinement stage was not shortened"; exit 1; }
sed -i -e 's|set directory .*|set directory = gap_rest_baseline|' \
  -e 's|^subsection torsional test$|&\n  set specimen from = run_small_out|' gap_rest_case.prm
grep -q "set specimen from = run_small_out" gap_rest_case.prm || { echo "no specimen from"; exit 1; }
rm -rf gap_rest_baseline
rm -rf gap_rest_out
gap_three_twins gap_rest '  set twin confinements = 50' > gap_rest.prm
"$exe" gap gap_rest.prm > gap_rest.log 2> gap_rest.err; status=$?
cat gap_rest.err
grep "\[pool\]" gap_rest.log
test $status -eq 2 || { echo "exit $status, not 2"; tail -20 gap_rest.log; exit 1; }
grep -q "'gap diagnosis/twin confinements' = 50 kPa: the specimen built in .* did not come to rest (its phase3 ended at t = .* s with an rms speed of .* m/s)" gap_rest.err || { echo "not the expected message"; exit 1; }
test -s gap_rest_out/screening_50kPa_runs/baseline/phase3/stage.csv || { echo "no 50 kPa specimen"; exit 1; }
for r in gap_rest_out/screening_50kPa_runs/rolling_resistance=*; do
  test ! -e "$r/twist.h5" || { echo "$r twisted a moving specimen"; exit 1; }
done
test -s gap_rest_out/screening_runs/rolling_resistance=0.1/twist.h5 || { echo "the 100 kPa run was lost"; exit 1; }
