# torshear_common: the base library every other one builds on (errors,
# report formatting, the strict CSV table, the process pool). It includes no other torshear
# library (tests/scripts/layout_check.sh).
add_library(torshear_common
  errors.cc
  csv_table.cc
  csv_writer.cc
  process_pool.cc
  inputs_record.cc
  version.cc
  default_text.cc
  file_checksum.cc
)
torshear_setup_target(torshear_common)
# one source of the version: project() in the top CMakeLists.txt; the
# commit as of configure time; the flags that change the numbers
find_package(Git QUIET)
set(TORSHEAR_GIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _git_result ERROR_QUIET)
  if(_git_result EQUAL 0 AND _commit)
    set(TORSHEAR_GIT_COMMIT "${_commit}")
  endif()
endif()
set(_flags "${CMAKE_BUILD_TYPE}")
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  string(APPEND _flags " -O3")
endif()
if(TORSHEAR_NATIVE AND TORSHEAR_HAS_MARCH_NATIVE)
  string(APPEND _flags " -march=native")
endif()
string(APPEND _flags " -fno-math-errno ${CMAKE_CXX_FLAGS}")
string(STRIP "${_flags}" _flags)
set_source_files_properties(version.cc PROPERTIES COMPILE_DEFINITIONS
  "TORSHEAR_VERSION=\"${PROJECT_VERSION}\";TORSHEAR_GIT_COMMIT=\"${TORSHEAR_GIT_COMMIT}\";TORSHEAR_BUILD_FLAGS=\"${_flags}\"")
torshear_install_library(torshear_common)
