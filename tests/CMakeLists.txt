# Unit tests (label unit) and verification cases (label verification);
# long runs carry the label slow and are not part of the default suite.
include(GoogleTest)
find_program(TORSHEAR_MPIEXEC NAMES mpirun mpiexec REQUIRED)

function(torshear_add_gtest name label)
  add_executable(${name} ${ARGN})
  torshear_setup_target(${name})
  target_link_libraries(${name} torshear_dem GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TORSHEAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name}
    PROPERTIES LABELS ${label}
    DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit)
add_subdirectory(verification)

# Every shipped .prm parses and validates (prm-check exits 0).
file(GLOB_RECURSE torshear_shipped_prm ${PROJECT_SOURCE_DIR}/examples/*.prm)
foreach(prm_file ${torshear_shipped_prm})
  file(RELATIVE_PATH prm_name ${PROJECT_SOURCE_DIR} ${prm_file})
  add_test(NAME "prm_check:${prm_name}"
    COMMAND torshear prm-check ${prm_file})
  set_tests_properties("prm_check:${prm_name}" PROPERTIES LABELS unit)
endforeach()

# Bad input on the command line: exit status 2, a message naming the entry,
# and no output written.
add_test(NAME cli_bad_input_exits_2_and_writes_nothing
  COMMAND bash -c "cd \"$0\" && rm -rf bad_friction_output_must_not_exist; \
    \"$1\" dem \"$2\" 2> err_cli_bad_input_exits_2_and_writes_nothing.txt; status=$?; cat err_cli_bad_input_exits_2_and_writes_nothing.txt; \
    test $status -eq 2 && grep -q friction err_cli_bad_input_exits_2_and_writes_nothing.txt && \
    test ! -e bad_friction_output_must_not_exist"
    ${CMAKE_CURRENT_BINARY_DIR} $<TARGET_FILE:torshear>
    ${PROJECT_SOURCE_DIR}/tests/data/bad_friction.prm)
set_tests_properties(cli_bad_input_exits_2_and_writes_nothing PROPERTIES LABELS unit)
# torshear gap: an unknown candidate, a range without the baseline and a twin
# confinement equal to the case's own stop
# before anything is written, naming the entry.
add_test(NAME cli_gap_bad_candidate_exits_2
  COMMAND bash -c "cd \"$0\" && rm -rf gap_bad_output_must_not_exist; \
    \"$1\" gap \"$2\" 2> err_gap_candidate.txt; status=$?; cat err_gap_candidate.txt; \
    test $status -eq 2 && grep -q \"'humidity' is not an effect\" err_gap_candidate.txt && \
    test ! -e gap_bad_output_must_not_exist"
    ${CMAKE_CURRENT_BINARY_DIR} $<TARGET_FILE:torshear>
    ${PROJECT_SOURCE_DIR}/tests/data/gap_bad_candidate.prm)
add_test(NAME cli_gap_bad_range_exits_2
  COMMAND bash -c "cd \"$0\" && rm -rf gap_bad_output_must_not_exist; \
    \"$1\" gap \"$2\" 2> err_gap_range.txt; status=$?; cat err_gap_range.txt; \
    test $status -eq 2 && grep -q \"contact damping/range\" err_gap_range.txt && \
    test ! -e gap_bad_output_must_not_exist"
    ${CMAKE_CURRENT_BINARY_DIR} $<TARGET_FILE:torshear>
    ${PROJECT_SOURCE_DIR}/tests/data/gap_bad_range.prm)
add_test(NAME cli_gap_bad_confinement_exits_2
  COMMAND bash -c "cd \"$0\" && rm -rf gap_bad_output_must_not_exist; \
    \"$1\" gap \"$2\" 2> err_gap_confinement.txt; status=$?; cat err_gap_confinement.txt; \
    test $status -eq 2 && grep -q \"'gap diagnosis/twin confinements': 100 kPa is the screening case's own\" err_gap_confinement.txt && \
    test ! -e gap_bad_output_must_not_exist"
    ${CMAKE_CURRENT_BINARY_DIR} $<TARGET_FILE:torshear>
    ${PROJECT_SOURCE_DIR}/tests/data/gap_bad_confinement.prm)
set_tests_properties(cli_gap_bad_candidate_exits_2 cli_gap_bad_range_exits_2
  cli_gap_bad_confinement_exits_2 PROPERTIES LABELS unit)

# torshear loops: one row per complete cycle of a closed-form Masing record
# (gamma_a = 1e-4, gamma_r = 6e-4: D = 3.268 % from science notes 3.5), and
# exit status 2 without output for a record of less than one cycle.
add_test(NAME cli_loops_masing_record
  COMMAND bash -c "out=$(\"$0\" loops \"$1\") || exit 1; echo \"$out\"; \
    echo \"$out\" | awk -F, 'NR == 2 { d = $4 - 0.032684; exit !(d < 2e-4 && d > -2e-4) }'"
    $<TARGET_FILE:torshear>
    ${PROJECT_SOURCE_DIR}/examples/curves_data/masing_loops_1e-2pc.csv)
add_test(NAME cli_loops_bad_record_exits_2
  COMMAND bash -c "printf 'time,gamma,tau\\n0,0,0\\n1,1,1\\n2,nan,0\\n' > short_cli_loops_bad_record_exits_2.csv; \
    out=$(\"$0\" loops short_cli_loops_bad_record_exits_2.csv 2> err_cli_loops_bad_record_exits_2.txt); status=$?; cat err_cli_loops_bad_record_exits_2.txt; \
    test $status -eq 2 && test -z \"$out\" && grep -q 'short_cli_loops_bad_record_exits_2.csv:4' err_cli_loops_bad_record_exits_2.txt"
    $<TARGET_FILE:torshear>)
set_tests_properties(cli_loops_masing_record cli_loops_bad_record_exits_2
  PROPERTIES LABELS unit)

# torshear curves: the shipped lab example end to end (tables and plots)
add_test(NAME cli_curves_lab_example
  COMMAND bash -c "sed -e 's|= ../data|= ${PROJECT_SOURCE_DIR}/data|' \
    -e 's|curves_data/|${PROJECT_SOURCE_DIR}/examples/curves_data/|g' \
    -e 's|docs/figures/lab_curves|curves_out|' \"$1\" > lab_curves.prm && \
    rm -rf curves_out && \"$0\" curves lab_curves.prm && \
    test -s curves_out/fits.md && test -s curves_out/curves_TS1-100-01.png && \
    test -s curves_out/curves_TS2-100-01.svg && test -s curves_out/loops.png && \
    grep -q darendeli curves_out/fits.csv"
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/examples/lab_curves.prm)
set_tests_properties(cli_curves_lab_example PROPERTIES LABELS verification)

# torshear continuum end to end on 2 ranks, and a bad input (exit status 2,
# message naming the entry, nothing written).
add_test(NAME cli_continuum_small_np2
  COMMAND bash -c "rm -rf continuum_small_output && \
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    ${TORSHEAR_MPIEXEC} --oversubscribe -np 2 \"$0\" continuum \"$1\" && \
    test -s continuum_small_output/summary.csv && \
    test -s continuum_small_output/continuum.pvd && \
    test -s continuum_small_output/height_profile_2.csv && \
    test $(grep -c '^[12],' continuum_small_output/summary.csv) -eq 2"
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/continuum_small.prm)
add_test(NAME cli_continuum_bad_input_exits_2
  COMMAND bash -c "rm -rf continuum_bad_output_must_not_exist; \
    \"$0\" continuum \"$1\" 2> err_cli_continuum_bad_input_exits_2.txt; status=$?; cat err_cli_continuum_bad_input_exits_2.txt; \
    test $status -eq 2 && grep -q 'rigid band height' err_cli_continuum_bad_input_exits_2.txt && \
    test ! -e continuum_bad_output_must_not_exist"
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/continuum_bad_band.prm)
set_tests_properties(cli_continuum_small_np2 PROPERTIES LABELS "verification;mpi" PROCESSORS 2)
set_tests_properties(cli_continuum_bad_input_exits_2 PROPERTIES LABELS unit)

# A run killed with SIGKILL after its first checkpoint and restarted from it
# ends byte-identical (final state and time series) to an uninterrupted run;
# SIGTERM (a batch system's time limit) stops it at a checkpoint written at
# the step it is in, with status 143 and a message, and it resumes the same.
foreach(sig KILL TERM)
  string(TOLOWER ${sig} sig_name)
  add_test(NAME cli_sig${sig_name}_restart_is_bitwise_identical
    COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/restart_after_signal_test.sh
      $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/restart_case.prm
      ${sig})
  set_tests_properties(cli_sig${sig_name}_restart_is_bitwise_identical
    PROPERTIES LABELS verification)
endforeach()
# The same run's state packed, moved to another directory and resumed there
# (scripts/run_state.sh: how a long run is carried between machines).
add_test(NAME cli_run_state_moved_resumes_bitwise
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/run_state_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/restart_case.prm
    ${PROJECT_SOURCE_DIR}/scripts/run_state.sh)
set_tests_properties(cli_run_state_moved_resumes_bitwise PROPERTIES LABELS verification)
add_test(NAME run_state_pack_carries_what_resume_reads
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/run_state_stages_test.sh
    ${PROJECT_SOURCE_DIR}/scripts/run_state.sh)
set_tests_properties(run_state_pack_carries_what_resume_reads PROPERTIES LABELS unit)
# The reduced specimen through the three phases (physics of the end state,
# byte-identical resume of phase 3 after SIGKILL), and its bad inputs.
add_test(NAME cli_specimen_small_three_phases
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/specimen_small_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
set_tests_properties(cli_specimen_small_three_phases PROPERTIES
  LABELS verification PROCESSORS 2 TIMEOUT 300)
add_test(NAME cli_specimen_missing_checkpoint_exits_2
  COMMAND bash -c "rm -rf specimen_missing_out; \
    sed 's|set directory .*|set directory = specimen_missing_out|' \"$1\" > missing.prm; \
    \"$0\" specimen missing.prm --from-phase 3 2> err_specimen_missing.txt; status=$?; cat err_specimen_missing.txt; \
    test $status -eq 2 && grep -q 'phase2.h5' err_specimen_missing.txt && \
    test ! -e specimen_missing_out"
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
add_test(NAME cli_specimen_membrane_overlap_exits_2
  COMMAND bash -c "rm -rf specimen_overlap_out; \
    sed -e 's|set directory .*|set directory = specimen_overlap_out|' \
      -e 's|set membrane spheres per ring = 60|set membrane spheres per ring = 70|' \"$1\" > overlap.prm; \
    \"$0\" specimen overlap.prm 2> err_specimen_overlap.txt; status=$?; cat err_specimen_overlap.txt; \
    test $status -eq 2 && grep -q 'membrane spheres per ring' err_specimen_overlap.txt && \
    test ! -e specimen_overlap_out"
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
set_tests_properties(cli_specimen_missing_checkpoint_exits_2
  cli_specimen_membrane_overlap_exits_2 PROPERTIES LABELS unit)
# torshear run --threads: a bad count stops with the option, its value and
# the allowed range, before anything is written
add_test(NAME cli_run_bad_threads_exits_2
  COMMAND bash -c "rm -rf run_threads_out; \
    sed 's|set directory .*|set directory = run_threads_out|' \"$1\" > threads.prm; \
    \"$0\" run threads.prm --threads 0 2> err_run_threads.txt; status=$?; cat err_run_threads.txt; \
    test $status -eq 2 && grep -q \"'--threads' = '0'.*\\[1, 256\\]\" err_run_threads.txt && \
    test ! -e run_threads_out"
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
set_tests_properties(cli_run_bad_threads_exits_2 PROPERTIES LABELS unit)
# The cyclic torsional shear test through the whole pipeline on the reduced
# specimen (physical sanity of G and D, report and figures; 85-110 s measured).
add_test(NAME cli_run_small_pipeline
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/run_small_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
set_tests_properties(cli_run_small_pipeline PROPERTIES
  LABELS verification PROCESSORS 2 TIMEOUT 400
  FIXTURES_SETUP small_twist)
# The rest stage before the test on that specimen: ends at its first window
# with an easy tolerance, runs to its max time with one no specimen meets,
# refuses a max time shorter than a window (about 60 s).
add_test(NAME cli_run_rest_stage
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/run_rest_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
set_tests_properties(cli_run_rest_stage PROPERTIES
  LABELS verification PROCESSORS 2 TIMEOUT 400
  FIXTURES_REQUIRED small_twist RESOURCE_LOCK small_twist_out)
# The gap diagnosis on that run: planted rolling resistance and apparatus
# compliance found by the twins, the null twin clean in every draw, the full
# baseline's profiles remade and read (about 100 s); and the signatures of
# the DEM-level effects (about 190 s).
add_test(NAME cli_gap_small_twins
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/gap_small_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
add_test(NAME cli_gap_effect_signatures
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/gap_signatures_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
# The twins at a second confinement (50 kPa) on that run: the specimen
# built again there, every run side by side, both confinements fitted.
add_test(NAME cli_gap_twin_confinements
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/gap_confinements_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
# A twin confinement whose specimen is still moving stops the diagnosis.
add_test(NAME cli_gap_confinement_not_at_rest_exits_2
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/gap_confinement_rest_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
set_tests_properties(cli_gap_small_twins cli_gap_effect_signatures
  cli_gap_twin_confinements cli_gap_confinement_not_at_rest_exits_2 PROPERTIES
  LABELS verification PROCESSORS 2 TIMEOUT 400
  FIXTURES_REQUIRED small_twist RESOURCE_LOCK small_twist_out)
