add_executable(torshear
  torshear.cc
  dem_command.cc
  prm_check_command.cc
  prm_template_command.cc
  load_parameters.cc
  loops_command.cc
  curves_command.cc
  continuum_command.cc
  measure_command.cc
  specimen_command.cc
  run_command.cc
  gap_command.cc
)
torshear_setup_target(torshear)
target_link_libraries(torshear torshear_gap torshear_torsion torshear_analysis
  torshear_specimen torshear_fem torshear_dem torshear_common)
target_compile_definitions(torshear PRIVATE
  TORSHEAR_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/scripts")
