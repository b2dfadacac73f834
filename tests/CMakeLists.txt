# Unit tests (label unit) and verification cases (label verification);
# long runs carry the label slow and are not part of the default suite.
include(GoogleTest)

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
    \"$1\" dem \"$2\" 2> err.txt; status=$?; cat err.txt; \
    test $status -eq 2 && grep -q friction err.txt && \
    test ! -e bad_friction_output_must_not_exist"
    ${CMAKE_CURRENT_BINARY_DIR} $<TARGET_FILE:torshear>
    ${PROJECT_SOURCE_DIR}/tests/data/bad_friction.prm)
set_tests_properties(cli_bad_input_exits_2_and_writes_nothing PROPERTIES LABELS unit)
