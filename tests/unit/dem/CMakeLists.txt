torshear_add_gtest(dem_unit_tests unit
  contact_policies_test.cc
)
