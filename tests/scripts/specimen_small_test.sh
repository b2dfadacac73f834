#!/bin/bash
# The reduced specimen through all three phases, then phase 3 again killed
# (SIGKILL) after its first checkpoint and resumed: the resumed phase must
# end byte-identical to the uninterrupted one. Checks the physics of the
# end state from stage.csv: at rest, the axial load carried by the soil
# (force balance of the cap within 5 %), membrane share below 10 %, a
# void ratio of a granular packing.
# usage: specimen_small_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
rm -rf specimen_small_full specimen_small_killed
sed 's|set directory .*|set directory = specimen_small_full|' "$case_file" > full.prm
sed 's|set directory .*|set directory = specimen_small_killed|' "$case_file" > killed.prm
"$exe" specimen full.prm > full.log 2>&1 || { tail -20 full.log; exit 1; }
grep -E '^\[phase[0-9_a-z]*\] (at rest|NOT)' full.log
for s in phase1 phase2_seating phase2 phase3; do
  test -f specimen_small_full/$s.h5 || { echo "no end checkpoint of $s"; exit 1; }
done
test -s specimen_small_full/phase3/snapshots.xmf || { echo "no XDMF"; exit 1; }
test -s specimen_small_full/specimen_report.md || { echo "no report"; exit 1; }
awk -F, '$1 == "phase3" {
  load = 100e3 * 3.14159265 * 0.010 ^ 2
  ok = 1
  if ($5 != 1) { print "phase 3 not at rest"; ok = 0 }
  if ($14 + $15 < 0.95 * load || $14 + $15 > 1.05 * load) { print "cap force balance off:", $14 + $15, "vs", load; ok = 0 }
  if ($15 > 0.1 * load) { print "membrane carries", $15, "N of", load; ok = 0 }
  if ($10 < 0.5 || $10 > 1.0) { print "void ratio", $10; ok = 0 }
  if ($8 != 300) { print "soil count", $8; ok = 0 }
  exit !ok }' specimen_small_full/phase3/stage.csv || exit 1
# phase 3 again from the phase-2 checkpoint, killed, resumed
mkdir -p specimen_small_killed
cp specimen_small_full/phase2.h5 specimen_small_killed/
"$exe" specimen killed.prm --from-phase 3 > killed.log 2>&1 & pid=$!
for i in $(seq 1 1200); do [ -f specimen_small_killed/phase3/checkpoint.h5 ] && break; sleep 0.1; done
sleep 0.3; kill -9 $pid; wait $pid 2>/dev/null
test -f specimen_small_killed/phase3/checkpoint.h5 || { echo "no checkpoint written"; exit 1; }
test ! -f specimen_small_killed/phase3.h5 || { echo "phase 3 ended before the kill"; exit 1; }
"$exe" specimen killed.prm --resume > resumed.log 2>&1 || { tail -20 resumed.log; exit 1; }
grep -q "resumed from" resumed.log || { echo "did not resume"; exit 1; }
cmp specimen_small_full/phase3/final_state.csv specimen_small_killed/phase3/final_state.csv &&
cmp specimen_small_full/phase3/energies.csv specimen_small_killed/phase3/energies.csv &&
echo "resumed phase 3 is byte-identical"
