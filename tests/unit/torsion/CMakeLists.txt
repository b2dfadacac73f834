torshear_add_gtest(torsion_unit_tests unit
  profile_metrics_test.cc
  emt_test.cc
  settle_check_test.cc
)
target_link_libraries(torsion_unit_tests torshear_torsion)
