#!/bin/bash
# The DEM-level effects of the gap catalogue change what their signatures
# say, on the reduced specimen of the end-to-end test (its finished run,
# run_small_out, is the baseline): each effect at the end of its range,
# one run each (torshear gap with twins off), then
#   contact stiffness x 0.25: small-strain G ratio inside [0.3, 0.6]
#     (Hertz contacts at fixed pressure: G0 ~ E^(2/3), 0.40; coordination
#     grows as the softer contacts overlap more);
#   rolling resistance mu_r = 0.1: small-strain G within 20 %, the
#     large-strain G/G0 not lower (rolling resistance delays degradation);
#   loading rate x 2 (period / transit 20 -> 40): D lower at the smallest
#     amplitude (the dashpot's share falls with the rate), small-strain G
#     within 20 %;
#   contact damping e = 0.2 -> 0.95 at this quasi-static rate: nothing it
#     should not change: G within 10 % and D within 2 points at every
#     amplitude (the dashpot's share is small here).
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
awk -F, '$1 == "screening" { e = $2; gsub(/"/, "", e); G[e, $3, $4] = $6; D[e, $3, $4] = $7
    if ($4 + 0 > n) n = $4 + 0 }
  function show(e, b, x,   i) {
    for (i = 0; i <= n; i++)
      printf "%s %s -> %s, amplitude %d: G %.4g -> %.4g Pa, D %.2f -> %.2f %%\n", e, b, x, i, G[e, b, i], G[e, x, i], D[e, b, i], D[e, x, i] }
  END { bad = 0
    show("contact stiffness", "1", "0.25"); show("rolling resistance", "0", "0.1")
    show("loading rate", "20", "40"); show("contact damping", "0.2", "0.95")
    r = G["contact stiffness", "0.25", 0] / G["contact stiffness", "1", 0]
    printf "contact stiffness: G0(0.25) / G0(1) = %.3f (Hertz 0.397)\n", r
    if (!(r > 0.3 && r < 0.6)) { print "contact stiffness signature fails"; bad = 1 }
    gr = G["rolling resistance", "0.1", 0] / G["rolling resistance", "0", 0]
    sb = G["rolling resistance", "0", n] / G["rolling resistance", "0", 0]
    sx = G["rolling resistance", "0.1", n] / G["rolling resistance", "0.1", 0]
    printf "rolling resistance: G0 ratio %.3f, large-strain G/G0 %.3f -> %.3f\n", gr, sb, sx
    if (!(gr > 0.8 && gr < 1.2 && sx >= 0.97 * sb)) { print "rolling resistance signature fails"; bad = 1 }
    lr = G["loading rate", "40", 0] / G["loading rate", "20", 0]
    printf "loading rate: G0 ratio %.3f\n", lr
    if (!(lr > 0.8 && lr < 1.2 && D["loading rate", "40", 0] < D["loading rate", "20", 0])) { print "loading rate signature fails"; bad = 1 }
    for (i = 0; i <= n; i++) {
      cg = G["contact damping", "0.95", i] / G["contact damping", "0.2", i]
      cd = D["contact damping", "0.95", i] - D["contact damping", "0.2", i]
      if (!(cg > 0.9 && cg < 1.1 && cd > -2 && cd < 2)) { print "contact damping changed G or D at amplitude", i; bad = 1 } }
    exit bad }' gap_sig_out/responses.csv
