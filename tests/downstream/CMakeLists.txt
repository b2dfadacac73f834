# A tiny project outside the tree that uses an installed torshear through
# find_package (tests/scripts/install_downstream_test.sh builds and runs it).
cmake_minimum_required(VERSION 3.13)
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Build type" FORCE)
endif()
deal_ii_initialize_cached_variables()
project(torshear_downstream LANGUAGES CXX)
find_package(torshear 0.1 REQUIRED)
add_executable(downstream main.cc)
deal_ii_setup_target(downstream)
target_link_libraries(downstream torshear::torshear_dem
  torshear::torshear_common)
