add_executable(torshear
  torshear.cc
  dem_command.cc
  prm_check_command.cc
  prm_template_command.cc
  load_parameters.cc
)
torshear_setup_target(torshear)
target_link_libraries(torshear torshear_dem)
