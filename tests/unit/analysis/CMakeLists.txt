torshear_add_gtest(analysis_unit_tests unit
  hysteresis_loops_test.cc
  degradation_models_test.cc
  lab_data_test.cc
  response_quality_test.cc
)
target_link_libraries(analysis_unit_tests torshear_analysis)
