torshear_add_gtest(gap_unit_tests unit
  measurement_chain_test.cc
  attribution_test.cc
  identifiability_test.cc
  conditions_test.cc
  emulation_error_test.cc
  twin_noise_test.cc
)
target_link_libraries(gap_unit_tests torshear_gap)
