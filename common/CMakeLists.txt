# torshear_common: the base library every other one builds on (errors,
# report formatting, the strict CSV table, the process pool). It includes no other torshear
# library (tests/scripts/layout_check.sh).
add_library(torshear_common
  errors.cc
  csv_table.cc
  process_pool.cc
  inputs_record.cc
  version.cc
  default_text.cc
)
torshear_setup_target(torshear_common)
# one source of the version: project() in the top CMakeLists.txt
set_source_files_properties(version.cc PROPERTIES
  COMPILE_DEFINITIONS TORSHEAR_VERSION="${PROJECT_VERSION}")
