torshear_add_gtest(specimen_unit_tests unit
  measurement_test.cc
  geometry_test.cc
  builder_test.cc
  twist_schedule_test.cc
  stage_record_test.cc
  cached_inputs_test.cc
)
target_link_libraries(specimen_unit_tests torshear_specimen)
