#!/bin/bash
# The reduced specimen confined by the FE membrane at 200 kPa (the pressure
# at which the tethered membrane lost grains on the full G1 specimen), then
# phase 3 killed (SIGKILL) after its first checkpoint and resumed: the
# membrane's state is in the checkpoint, so the resumed phase must end
# byte-identical to the uninterrupted one. Checks of the end of phase 3
# (stage.csv, final_state.csv): at rest; every grain inside the membrane's
# reference cylinder (no centre beyond R - r/2; the pressure moves the
# membrane inwards); the cap's force balance, soil + membrane (contacts and
# seal) = p pi R^2 within 5 %; the membrane's share below 25 % and the
# strip-averaged mean stress within [0.7, 1.1] p. Those two are looser than
# the full specimen's (docs/membrane.md): with three grains across, the
# membrane spans pores a grain wide, and its tension, which carries part of
# the pressure to the seals, is of the order 2 T / (R p) of the load
# (T from the membrane's dip into a pore, about 0.2 at R = 10 mm and
# 200 kPa, about 0.09 at R = 25 mm). The membrane's VTU snapshots beside
# every particle snapshot.
# The membrane is the default one (128 cells around, 0.49 mm here). Known
# fragile (docs/membrane.md): the same case with 96 cells around blows up
# in phase 3, so this test is not yet evidence of robustness; label slow.
# usage: specimen_fe_membrane_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
p=200e3
rm -rf fe_full fe_killed
make_case() {
  sed -e "s|set directory .*|set directory = $1|" \
      -e "s|set confining pressure .*|set confining pressure = $p|" \
      -e "s|^\( *\)set membrane seal .*|&\n\1set membrane = fe|" "$case_file"
}
make_case fe_full > fe_full.prm
make_case fe_killed > fe_killed.prm
grep -q "set membrane = fe" fe_full.prm || { echo "case not switched to fe"; exit 1; }
"$exe" specimen fe_full.prm > fe_full.log 2>&1 || { tail -20 fe_full.log; exit 1; }
grep -E '^\[phase[0-9_a-z]*\] (at rest|NOT)' fe_full.log
s=fe_full/phase3
awk -F, -v p=$p '$1 == "phase3" {
  load = p * 3.14159265 * 0.010 ^ 2
  ok = 1
  if ($5 != 1) { print "phase 3 not at rest"; ok = 0 }
  if ($14 + $15 < 0.95 * load || $14 + $15 > 1.05 * load) { print "cap force balance off: soil", $14, "+ membrane", $15, "N vs", load; ok = 0 }
  if ($15 > 0.25 * load) { print "the membrane carries", $15, "N of", load; ok = 0 }
  if ($13 < 0.7 * p || $13 > 1.1 * p) { print "strip-averaged mean stress", $13, "Pa, target", p; ok = 0 }
  if ($8 != 300) { print "soil count", $8; ok = 0 }
  if ($10 < 0.4 || $10 > 1.0) { print "void ratio", $10; ok = 0 }
  printf "cap on soil %.4f and on the membrane %.4f of the load, strip mean stress %.4f of p, e %.3f\n", $14 / load, $15 / load, $13 / p, $10
  exit !ok }' $s/stage.csv || exit 1
awk -F, 'NR > 2 && $11 == "glass" { r = sqrt($1 * $1 + $2 * $2);
  if (r + 0.5 * $10 > 0.010) { out++ } if (r + $10 > worst) worst = r + $10 }
  END { printf "outermost grain surface at r = %.6f m (R = 0.010)\n", worst;
        if (out) { print out, "grains beyond R - r/2"; exit 1 } }' $s/final_state.csv || exit 1
n_h5=$(ls $s/snapshot_*.h5 | wc -l); n_vtu=$(ls $s/membrane_*.vtu 2>/dev/null | wc -l)
[ "$n_h5" -gt 0 ] && [ "$n_h5" = "$n_vtu" ] || { echo "$n_h5 particle snapshots, $n_vtu membrane snapshots"; exit 1; }
[ "$(grep -c '<DataSet' $s/membrane.pvd)" = "$n_vtu" ] || { echo "membrane.pvd does not list every VTU"; exit 1; }
# phase 3 again from the phase-2 checkpoint, killed, resumed
mkdir -p fe_killed
cp fe_full/phase2.h5 fe_killed/
"$exe" specimen fe_killed.prm --from-phase 3 > fe_killed.log 2>&1 & pid=$!
for i in $(seq 1 1200); do [ -f fe_killed/phase3/checkpoint.h5 ] && break; sleep 0.1; done
sleep 0.3; kill -9 $pid; wait $pid 2>/dev/null
test -f fe_killed/phase3/checkpoint.h5 || { echo "no checkpoint written"; exit 1; }
test ! -f fe_killed/phase3.h5 || { echo "phase 3 ended before the kill"; exit 1; }
"$exe" specimen fe_killed.prm --resume > fe_resumed.log 2>&1 || { tail -20 fe_resumed.log; exit 1; }
grep -q "resumed from" fe_resumed.log || { echo "did not resume"; exit 1; }
for f in final_state.csv energies.csv membrane.pvd; do
  cmp $s/$f fe_killed/phase3/$f || exit 1
done
for f in $s/membrane_*.vtu; do cmp "$f" fe_killed/phase3/$(basename "$f") || exit 1; done
echo "resumed phase 3 with the FE membrane is byte-identical"
