# The fuzz driver (docs/verification/fuzzing.md) and every library it reads
# through, compiled a second time with AddressSanitizer and
# UndefinedBehaviorSanitizer at -O1: a sanitizer report aborts the run
# (-fno-sanitize-recover). Third-party libraries (deal.II, HDF5) are not
# instrumented. Off with -DTORSHEAR_FUZZ=OFF (the ctest is then absent).
option(TORSHEAR_FUZZ "Build the sanitized fuzz driver of the readers" ON)
if(NOT TORSHEAR_FUZZ)
  return()
endif()

set(_sanitize -fsanitize=address,undefined -fno-sanitize-recover=all
  -fno-omit-frame-pointer)
# GCC's -Wmaybe-uninitialized gives false positives under the sanitizers'
# instrumentation (36 of them in libstdc++'s <regex> and <functional>)
set(_sanitize_warnings -Wno-maybe-uninitialized)
set(_fuzz_libs torshear_common torshear_dem torshear_specimen torshear_fem
  torshear_analysis torshear_torsion torshear_gap)

# the same sources as `lib`, sanitized; the per-source definitions of the
# library's directory (the version, the script directory) carried over
function(torshear_sanitized_copy lib)
  get_target_property(_sources ${lib} SOURCES)
  get_target_property(_dir ${lib} SOURCE_DIR)
  set(_absolute)
  foreach(_s IN LISTS _sources)
    if(NOT IS_ABSOLUTE ${_s})
      set(_s ${_dir}/${_s})
    endif()
    get_source_file_property(_defs ${_s} DIRECTORY ${_dir} COMPILE_DEFINITIONS)
    if(_defs)
      set_property(SOURCE ${_s} PROPERTY COMPILE_DEFINITIONS "${_defs}")
    endif()
    list(APPEND _absolute ${_s})
  endforeach()
  add_library(${lib}_sanitized STATIC EXCLUDE_FROM_ALL ${_absolute})
  deal_ii_setup_target(${lib}_sanitized)
  target_include_directories(${lib}_sanitized PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${lib}_sanitized OpenMP::OpenMP_CXX Eigen3::Eigen
    CLI11::CLI11)
  target_compile_options(${lib}_sanitized PRIVATE -O1 -g -fno-math-errno
    ${_sanitize} ${_sanitize_warnings})
endfunction()

set(_sanitized)
foreach(_lib IN LISTS _fuzz_libs)
  torshear_sanitized_copy(${_lib})
  list(PREPEND _sanitized ${_lib}_sanitized) # dependants first
endforeach()

add_executable(fuzz_readers
  fuzz_readers.cc
  fuzz_harness.cc
  fuzz_seeds.cc
  mutator.cc
  hdf5_mutator.cc
  ${PROJECT_SOURCE_DIR}/apps/case_check.cc
  ${PROJECT_SOURCE_DIR}/apps/load_parameters.cc
)
deal_ii_setup_target(fuzz_readers)
target_include_directories(fuzz_readers PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_readers PRIVATE -O1 -g ${_sanitize}
  ${_sanitize_warnings})
target_link_libraries(fuzz_readers ${_sanitized} OpenMP::OpenMP_CXX
  Eigen3::Eigen CLI11::CLI11 ${_sanitize})
