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
add_subdirectory(fuzz)
# Every reader fed 10 500 mutated inputs from a fixed seed under ASan and
# UBSan (docs/verification/fuzzing.md).
if(TORSHEAR_FUZZ)
  add_test(NAME fuzz_readers_sanitized
    COMMAND fuzz_readers ${PROJECT_SOURCE_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work)
  set_tests_properties(fuzz_readers_sanitized PROPERTIES
    LABELS verification TIMEOUT 900)
endif()

# Every shipped .prm parses and validates (prm-check exits 0).
file(GLOB_RECURSE torshear_shipped_prm ${PROJECT_SOURCE_DIR}/examples/*.prm)
foreach(prm_file ${torshear_shipped_prm})
  file(RELATIVE_PATH prm_name ${PROJECT_SOURCE_DIR} ${prm_file})
  add_test(NAME "prm_check:${prm_name}"
    COMMAND torshear prm-check ${prm_file})
  set_tests_properties("prm_check:${prm_name}" PROPERTIES LABELS unit)
endforeach()

# Command-line cases of one shape (bad input: exit status 2, a message naming
# the entry, no output written), one row each in tests/scripts/exit_cases.tsv.
file(STRINGS ${PROJECT_SOURCE_DIR}/tests/scripts/exit_cases.tsv
  torshear_exit_cases REGEX "^cli_")
foreach(exit_case ${torshear_exit_cases})
  string(REGEX REPLACE "\t.*" "" exit_case_name "${exit_case}")
  add_test(NAME ${exit_case_name}
    COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/exit_case_test.sh
      $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR} ${exit_case_name})
  set_tests_properties(${exit_case_name} PROPERTIES LABELS unit)
endforeach()

# torshear COMMAND --help for every command: usage, arguments, an example
# whose files exist; a missing argument named with exit 2
add_test(NAME cli_help_for_every_command
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/help_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_help_for_every_command PROPERTIES LABELS unit)

# torshear prm-template COMMAND: a starting case per command that passes
# prm-check from another directory
add_test(NAME cli_prm_template_cases_pass_prm_check
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/prm_template_test.sh
    $<TARGET_FILE:torshear>)
set_tests_properties(cli_prm_template_cases_pass_prm_check PROPERTIES
  LABELS unit)

# torshear loops: one row per complete cycle of a closed-form Masing record
# (gamma_a = 1e-4, gamma_r = 6e-4: D = 3.268 % from science notes 3.5), and
# exit status 2 without output for a record of less than one cycle.
add_test(NAME cli_loops_masing_record
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/loops_test.sh
    $<TARGET_FILE:torshear> masing
    ${PROJECT_SOURCE_DIR}/examples/curves_data/masing_loops_1e-2pc.csv)
add_test(NAME cli_loops_bad_record_exits_2
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/loops_test.sh
    $<TARGET_FILE:torshear> short)
set_tests_properties(cli_loops_masing_record cli_loops_bad_record_exits_2
  PROPERTIES LABELS unit)

# torshear curves: the shipped lab example end to end (tables and plots)
add_test(NAME cli_curves_lab_example
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/curves_example_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_curves_lab_example PROPERTIES LABELS verification)

# cmake --install into a staging prefix and a downstream project built
# against it with find_package(torshear).
add_test(NAME install_and_downstream_find_package
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/install_downstream_test.sh
    ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_and_downstream_find_package PROPERTIES
  LABELS unit TIMEOUT 300)

# torshear continuum end to end on 2 ranks.
add_test(NAME cli_continuum_small_np2
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/continuum_np2_test.sh
    $<TARGET_FILE:torshear> ${TORSHEAR_MPIEXEC}
    ${PROJECT_SOURCE_DIR}/tests/data/continuum_small.prm)
set_tests_properties(cli_continuum_small_np2 PROPERTIES LABELS "verification;mpi" PROCESSORS 2)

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
# byte-identical resume of phase 3 after SIGKILL; 94 s on a clean clone):
# label slow, so that the default labels stay under 15 minutes (887 s with
# it on a clean clone of the stop that moved it).
add_test(NAME cli_specimen_small_three_phases
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/specimen_small_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
set_tests_properties(cli_specimen_small_three_phases PROPERTIES
  LABELS slow PROCESSORS 2 TIMEOUT 300)
# The reduced specimen confined by the FE membrane at 200 kPa: at rest, no
# grain outside, cap load on the soil (5 %), mean stress (10 %), membrane
# snapshots, a byte-identical resume of phase 3 after SIGKILL.
add_test(NAME cli_specimen_fe_membrane_200kpa
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/specimen_fe_membrane_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
set_tests_properties(cli_specimen_fe_membrane_200kpa PROPERTIES
  LABELS slow PROCESSORS 2 TIMEOUT 600)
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
set_tests_properties(cli_gap_small_twins cli_gap_effect_signatures PROPERTIES
  LABELS verification PROCESSORS 2 TIMEOUT 400
  FIXTURES_REQUIRED small_twist RESOURCE_LOCK small_twist_out)
# The two second-confinement tests build a specimen of their own (301 s and
# 200 s measured on 2 cores): label slow, run with ctest -L slow.
set_tests_properties(cli_gap_twin_confinements
  cli_gap_confinement_not_at_rest_exits_2 PROPERTIES
  LABELS slow PROCESSORS 2 TIMEOUT 600
  FIXTURES_REQUIRED small_twist RESOURCE_LOCK small_twist_out)
# A specimen or twist made from other inputs is refused, naming the
# entries (seconds: every refusal comes before any stepping).
add_test(NAME cli_stale_cache_refused
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/stale_cache_test.sh
    $<TARGET_FILE:torshear>)
set_tests_properties(cli_stale_cache_refused PROPERTIES
  LABELS verification TIMEOUT 120
  FIXTURES_REQUIRED small_twist RESOURCE_LOCK small_twist_out)
# The reduced pipeline killed six times and resumed ends byte for byte as
# the uninterrupted run (about 5 minutes: label slow).
add_test(NAME cli_kill_resume_is_bitwise_identical
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/kill_resume_test.sh
    $<TARGET_FILE:torshear>)
set_tests_properties(cli_kill_resume_is_bitwise_identical PROPERTIES
  LABELS slow PROCESSORS 2 TIMEOUT 900
  FIXTURES_REQUIRED small_twist RESOURCE_LOCK small_twist_out)
# A stage that ends still moving fails the build (exit 3, its state kept);
# one accepted with --accept-not-at-rest is refused by run (about 20 s).
add_test(NAME cli_specimen_not_at_rest_exits_3
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/specimen_not_at_rest_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
set_tests_properties(cli_specimen_not_at_rest_exits_3 PROPERTIES
  LABELS verification PROCESSORS 2 TIMEOUT 300)
# The watchdogs stop a run with a diagnosis and keep its state (seconds).
add_test(NAME cli_watchdogs_stop_with_diagnosis
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/watchdog_test.sh
    $<TARGET_FILE:torshear> ${PROJECT_SOURCE_DIR}/tests/data/restart_case.prm)
set_tests_properties(cli_watchdogs_stop_with_diagnosis PROPERTIES
  LABELS verification)
# The library boundaries of docs/architecture.md (includes, file names).
add_test(NAME layout_library_boundaries
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/layout_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layout_library_boundaries PROPERTIES LABELS unit)
# The tree is formatted by its .clang-format.
add_test(NAME format_check
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/format_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format_check PROPERTIES LABELS unit)
# A command that does not distribute refuses more than one MPI rank.
add_test(NAME cli_run_on_two_ranks_refused
  COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/mpi_ranks_test.sh
    $<TARGET_FILE:torshear> ${TORSHEAR_MPIEXEC}
    ${PROJECT_SOURCE_DIR}/tests/data/specimen_small.prm)
set_tests_properties(cli_run_on_two_ranks_refused PROPERTIES
  LABELS unit PROCESSORS 2)
