torshear_add_gtest(coupling_unit_tests unit
  hysteresis_loops_test.cc
  degradation_models_test.cc
  lab_data_test.cc
  profile_metrics_test.cc
  measurement_chain_test.cc
  gap_attribution_test.cc
  gap_identifiability_test.cc
  gap_conditions_test.cc
  specimen_end_test.cc
  gap_emulation_error_test.cc
  response_quality_test.cc
  process_pool_test.cc
)
target_link_libraries(coupling_unit_tests torshear_coupling)
