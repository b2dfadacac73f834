cmake_minimum_required(VERSION 3.13)

# deal.II provides ParameterHandler (dem), the FE machinery (fem) and, through
# its configuration, MPI, PETSc and HDF5.
find_package(deal.II 9.4 REQUIRED
  HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Build type" FORCE)
endif()
deal_ii_initialize_cached_variables()

project(torshear VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED CONFIG) # the command line (apps/)
option(BUILD_TESTING "Build the tests (GoogleTest and the ctest cases)" ON)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
endif()

option(TORSHEAR_WARNINGS "Compile with -Wall -Wextra" ON)
option(TORSHEAR_NATIVE "Tune for the build machine (-march=native)" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-march=native" TORSHEAR_HAS_MARCH_NATIVE)
# GCC 12.0-12.2 warn "'__Y' may be used uninitialized" inside their own
# AVX-512 intrinsics (avx512fintrin.h initialises its undefined vectors with
# themselves) wherever Eigen's AVX-512 code is inlined into a project file:
# about 500 false warnings on a processor with AVX-512. Only there is that
# warning turned off, so that the project's own count stays visible at zero.
set(TORSHEAR_NO_MAYBE_UNINITIALIZED OFF)
if(TORSHEAR_NATIVE AND TORSHEAR_HAS_MARCH_NATIVE
   AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-march=native")
  check_cxx_source_compiles("
    #ifndef __AVX512F__
    #error no AVX-512
    #endif
    int main() { return 0; }" TORSHEAR_NATIVE_HAS_AVX512)
  unset(CMAKE_REQUIRED_FLAGS)
  if(TORSHEAR_NATIVE_HAS_AVX512)
    set(TORSHEAR_NO_MAYBE_UNINITIALIZED ON)
  endif()
endif()

include(GNUInstallDirs)
set(TORSHEAR_INSTALL_SCRIPTDIR ${CMAKE_INSTALL_DATADIR}/torshear/scripts)

# Common settings of every torshear target.
function(torshear_setup_target target)
  deal_ii_setup_target(${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/torshear>)
  target_link_libraries(${target} OpenMP::OpenMP_CXX Eigen3::Eigen)
  if(TORSHEAR_WARNINGS)
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
  # sqrt without errno: inlined and shared between the contact policies
  target_compile_options(${target} PRIVATE -fno-math-errno)
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${target} PRIVATE -O3)
  endif()
  if(TORSHEAR_NATIVE AND TORSHEAR_HAS_MARCH_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
  if(TORSHEAR_WARNINGS AND TORSHEAR_NO_MAYBE_UNINITIALIZED)
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# A library of the installed package (cmake --install, torshearConfig.cmake).
function(torshear_install_library target)
  set_property(GLOBAL APPEND PROPERTY TORSHEAR_LIBRARIES ${target})
endfunction()

add_subdirectory(common)
add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(coupling)
add_subdirectory(apps)
include(cmake/install.cmake)

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()
