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
#     within 20 %.
# usage: gap_signatures_test.sh TORSHEAR CASE.prm
set -u
exe=$1; case_file=$2
data=$(cd "$(dirname "$case_file")" && pwd)
test -s run_small_out/twist.h5 || { echo "run_small_out has no finished twist (fixture cli_run_small_pipeline)"; exit 1; }
sed -e 's|set directory .*|set directory = run_small_out|' \
    -e "s|set lab data .*|set lab data = $data/../../data/lab/lab_tests.csv|" \
    "$case_file" > gap_sig_case.prm
rm -rf gap_sig_out
cat > gap_sig.prm <<PRM
subsection gap diagnosis
  set screening case = gap_sig_case.prm
  set full case      = gap_sig_case.prm
  set lab data       = $data/../../data/lab/lab_tests.csv
  set fit tests      = TS1-100-01@0.1
  set held-out tests =
  set held-out cases =
  set candidates     = contact stiffness, rolling resistance, loading rate
  set twins          = false
  set confirm on full specimen = 0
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
end
PRM
"$exe" gap gap_sig.prm > gap_sig.log 2>&1 || { tail -30 gap_sig.log; exit 1; }
awk -F, '$1 == "screening" { e = $2; gsub(/"/, "", e); v = $3 + 0; i = $4 + 0
    key = e SUBSEP (v == base[e] ? "b" : "x")
    if (!(e in base)) base[e] = v
    G[e, (v == base[e] ? "b" : "x"), i] = $6; D[e, (v == base[e] ? "b" : "x"), i] = $7
    if (i > n) n = i }
  END { bad = 0
    for (e in base) for (i = 0; i <= n; i++)
      printf "%s amplitude %d: G %.4g -> %.4g, D %.2f -> %.2f\n", e, i, G[e, "b", i], G[e, "x", i], D[e, "b", i], D[e, "x", i]
    r = G["contact stiffness", "b", 0] / G["contact stiffness", "x", 0]
    # values are sorted: the first of contact stiffness is 0.25, not the baseline
    printf "contact stiffness: G0(0.25) / G0(1) = %.3f (Hertz 0.397)\n", r
    if (!(r > 0.3 && r < 0.6)) { print "contact stiffness signature fails"; bad = 1 }
    gr = G["rolling resistance", "x", 0] / G["rolling resistance", "b", 0]
    sb = G["rolling resistance", "b", n] / G["rolling resistance", "b", 0]
    sx = G["rolling resistance", "x", n] / G["rolling resistance", "x", 0]
    printf "rolling resistance: G0 ratio %.3f, large-strain G/G0 %.3f -> %.3f\n", gr, sb, sx
    if (!(gr > 0.8 && gr < 1.2 && sx >= 0.97 * sb)) { print "rolling resistance signature fails"; bad = 1 }
    lr = G["loading rate", "x", 0] / G["loading rate", "b", 0]
    printf "loading rate: G0 ratio %.3f, D %.2f -> %.2f\n", lr, D["loading rate", "b", 0], D["loading rate", "x", 0]
    if (!(lr > 0.8 && lr < 1.2 && D["loading rate", "x", 0] < D["loading rate", "b", 0])) { print "loading rate signature fails"; bad = 1 }
    exit bad }' gap_sig_out/responses.csv
