# Shared by the gap ctests (sourced): the reduced specimen's finished run
# (fixture cli_run_small_pipeline) as the case of both models, and the
# common head of the gap diagnosis input.
# gap_case CASE.prm NAME: writes NAME_case.prm; exits 1 without the fixture
gap_case() {
  data=$(cd "$(dirname "$1")" && pwd)
  test -s run_small_out/twist.h5 || { echo "run_small_out has no finished twist (fixture cli_run_small_pipeline)"; exit 1; }
  sed -e 's|set directory .*|set directory = run_small_out|' \
      -e "s|set lab data .*|set lab data = $data/../../data/lab/lab_tests.csv|" \
      "$1" > "$2_case.prm"
}
# gap_head NAME: the head of the 'gap diagnosis' subsection for NAME_case.prm
# (fit on TS1-100-01 at 0.1 Hz; no confirmation run; the case's own 10 ms at
# rest for runs with a changed law, so they differ from the baseline only by
# the law)
gap_head() {
  cat <<PRM
subsection gap diagnosis
  set screening case = $1_case.prm
  set full case      = $1_case.prm
  set lab data       = $data/../../data/lab/lab_tests.csv
  set fit tests      = TS1-100-01@0.1
  set held-out cases =
  set confirm on full specimen = 0
  set effect settle time = 0.01
PRM
}
# gap_three_twins NAME [LINE]: the whole input of the twins of three
# candidates on NAME_case.prm (rolling resistance by DEM runs, apparatus
# compliance and strain radius by the measurement chain; planted 0.8 of the
# way; 1e-2 % held out; output NAME_out), with LINE added to the subsection
gap_three_twins() {
  gap_head "$1"
  cat <<PRM
  set held-out tests = TS1-100-01@0.5
  set candidates     = rolling resistance, apparatus compliance, strain radius
  set twin planted fraction    = 0.8
  set twin held-out amplitudes = 1e-2
${2:-}
  set output directory = $1_out
  subsection rolling resistance
    set range       = 0, 0.1
    set grid points = 1
  end
  subsection apparatus compliance
    set range       = 0, 0.5
  end
end
PRM
}
