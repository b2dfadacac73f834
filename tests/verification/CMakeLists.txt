torshear_add_gtest(dem_verification_tests verification
  chung_ooi_test.cc
  conservation_test.cc
)
