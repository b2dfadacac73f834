#!/bin/bash
# The DEM-level effects of the gap catalogue change what their signatures
# say, on the reduced specimen of the end-to-end test (its finished run,
# run_small_out, is the baseline): each effect at the end of its range,
# one run each (torshear gap with twins off), then
#   contact stiffness x 0.25: small-strain G ratio inside [0.3, 0.6]
#     (Hertz contacts at fixed pressure: G0 ~ E^(2/3), 0.40; coordination
#     grows as the softer contacts overlap more, and 1e-3 % is already
#     non-linear in this specimen, where the softer contacts stay elastic
#     longer);
#   rolling resistance mu_r = 0.1: small-strain G within 20 %, the
#     large-strain G/G0 at least 10 % higher (rolling resistance delays
#     degradation; measured 1.23-1.52 times on seeds 3, 4, 5);
#   loading rate x 2 (period / transit 20 -> 40): D lower on the mean over
#     the amplitudes (the dashpot's share falls with the rate at every
#     amplitude; one amplitude alone is within this specimen's scatter),
#     small-strain G within 20 %;
#   contact damping e = 0.2 -> 0.95 at this quasi-static rate: nothing it
#     should not change: G within 10 % and D within 2 points at every
#     amplitude (the dashpot's share is small here).
# Each bound holds if it is met within 3 sigma of the two runs' own
# scatter: sigma of a run's two-cycle mean is |cycle 1 - mean| (G_scatter
# and D_scatter of responses.csv). A 300-bead specimen differs from
# packing to packing and from run to run (measured on seeds 3, 4 and 5:
# docs/results.md); without the scatter the bounds held on one packing
# only.
# usage: gap_signatures_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
. "$(dirname "$0")/gap_test_common.sh"
gap_case "$case_file" gap_sig
rm -rf gap_sig_out
{ gap_head gap_sig; cat <<PRM
  set held-out tests =
  set candidates     = contact stiffness, rolling resistance, loading rate, contact damping
  set twins          = false
  set output directory = gap_sig_out
  subsection contact stiffness
    set range       = 0.25, 1
    set grid points = 1
  end
  subsection rolling resistance
    set range       = 0, 0.1
    set grid points = 1
  end
  subsection loading rate
    set range       = 20, 40
    set grid points = 1
  end
  subsection contact damping
    set range       = 0.2, 0.95
    set grid points = 1
  end
end
PRM
} > gap_sig.prm
"$exe" gap gap_sig.prm > gap_sig.log 2>&1 || { tail -30 gap_sig.log; exit 1; }
# runs by name: the baseline's value of each effect is the baseline run
awk -F, '$1 == "screening" { e = $2; gsub(/"/, "", e); gsub(/ /, "_", e)
    k = ($3 == base[e]) ? "baseline" : e "=" $3
    G[k, $4] = $6; D[k, $4] = $7; sG[k, $4] = $8; sD[k, $4] = $9
    if ($4 + 0 > n) n = $4 + 0 }
  BEGIN { base["contact_stiffness"] = 1; base["rolling_resistance"] = 0
    base["loading_rate"] = 20; base["contact_damping"] = 0.2 }
  # ratio of G of runs a and b at amplitude i and its sigma
  function ratio(a, b, i) { return G[a, i] / G[b, i] }
  function sratio(a, b, i) { return ratio(a, b, i) * sqrt((sG[a, i] / G[a, i])^2 + (sG[b, i] / G[b, i])^2) }
  function sdiff(a, b, i) { return sqrt(sD[a, i]^2 + sD[b, i]^2) }
  # [x - 3 s, x + 3 s] meets [lo, hi]
  function within(x, s, lo, hi) { return x + 3 * s >= lo && x - 3 * s <= hi }
  function show(name, k,   i) {
    for (i = 0; i <= n; i++)
      printf "%s: amplitude %d: G %.4g -> %.4g Pa (ratio %.3f +- %.3f), D %.2f -> %.2f %% (+- %.2f)\n", name, i,
        G["baseline", i], G[k, i], ratio(k, "baseline", i), sratio(k, "baseline", i), D["baseline", i], D[k, i], sdiff(k, "baseline", i) }
  END { bad = 0; b = "baseline"
    k = "contact_stiffness=0.25"; show("contact stiffness 1 -> 0.25", k)
    r = ratio(k, b, 0); s = sratio(k, b, 0)
    printf "contact stiffness: G0(0.25) / G0(1) = %.3f +- %.3f (Hertz 0.397)\n", r, s
    if (!within(r, s, 0.3, 0.6)) { print "contact stiffness signature fails"; bad = 1 }
    k = "rolling_resistance=0.1"; show("rolling resistance 0 -> 0.1", k)
    gr = ratio(k, b, 0); s = sratio(k, b, 0)
    sb = G[b, n] / G[b, 0]; sx = G[k, n] / G[k, 0]
    printf "rolling resistance: G0 ratio %.3f +- %.3f, large-strain G/G0 %.3f -> %.3f\n", gr, s, sb, sx
    if (!(within(gr, s, 0.8, 1.2) && sx > 1.1 * sb)) { print "rolling resistance signature fails"; bad = 1 }
    k = "loading_rate=40"; show("loading rate 20 -> 40", k)
    lr = ratio(k, b, 0); s = sratio(k, b, 0); dd = 0
    for (i = 0; i <= n; i++) dd += (D[k, i] - D[b, i]) / (n + 1)
    printf "loading rate: G0 ratio %.3f +- %.3f, mean change of D %.2f points\n", lr, s, dd
    if (!(within(lr, s, 0.8, 1.2) && dd < 0)) { print "loading rate signature fails"; bad = 1 }
    k = "contact_damping=0.95"; show("contact damping 0.2 -> 0.95", k)
    for (i = 0; i <= n; i++) {
      cg = ratio(k, b, i); scg = sratio(k, b, i); cd = D[k, i] - D[b, i]; scd = sdiff(k, b, i)
      if (!(within(cg, scg, 0.9, 1.1) && within(cd, scd, -2, 2))) { print "contact damping changed G or D at amplitude", i; bad = 1 } }
    exit bad }' gap_sig_out/responses.csv
