torshear_add_gtest(dem_verification_tests verification
  chung_ooi_test.cc
  conservation_test.cc
)
torshear_add_gtest(coupling_verification_tests verification
  loop_noise_test.cc
)
target_link_libraries(coupling_verification_tests torshear_coupling)
