torshear_add_gtest(dem_unit_tests unit
  contact_policies_test.cc
  time_step_test.cc
  neighbor_list_test.cc
  parameters_test.cc
  particle_grading_test.cc
  force_partition_test.cc
  series_file_test.cc
  watchdog_test.cc
  attached_state_test.cc
)
