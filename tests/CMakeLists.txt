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
