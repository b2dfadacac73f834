add_executable(torshear
  torshear.cc
  command.cc
  dem_command.cc
  prm_check_command.cc
  case_check.cc
  prm_template_command.cc
  load_parameters.cc
  loops_command.cc
  curves_command.cc
  continuum_command.cc
  measure_command.cc
  specimen_command.cc
  run_command.cc
  gap_command.cc
  script_directory.cc
)
torshear_setup_target(torshear)
target_link_libraries(torshear torshear_gap torshear_torsion torshear_analysis
  torshear_specimen torshear_fem torshear_dem torshear_common CLI11::CLI11)
set_property(SOURCE script_directory.cc APPEND PROPERTY COMPILE_DEFINITIONS
  TORSHEAR_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/scripts"
  TORSHEAR_EXAMPLE_DIR="${PROJECT_SOURCE_DIR}/examples")
install(TARGETS torshear RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
