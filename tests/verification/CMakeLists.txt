torshear_add_gtest(dem_verification_tests verification
  chung_ooi_test.cc
  conservation_test.cc
)
torshear_add_gtest(coupling_verification_tests verification
  loop_noise_test.cc
)
target_link_libraries(coupling_verification_tests torshear_analysis)
torshear_add_gtest(membrane_verification_tests verification
  membrane_test.cc
  membrane_contact_test.cc
  fe_membrane_dem_test.cc
)
target_link_libraries(membrane_verification_tests torshear_exchange
  torshear_membrane)

# Continuum reference: deal.II + PETSc, run on 1 and 2 MPI ranks.
add_executable(continuum_verification_tests
  continuum_torsion_test.cc continuum_alongside_test.cc fe_cap_test.cc
  ../common/mpi_gtest_main.cc)
torshear_setup_target(continuum_verification_tests)
target_link_libraries(continuum_verification_tests torshear_torsion
  torshear_fem torshear_analysis GTest::gtest)
foreach(ranks 1 2)
  add_test(NAME continuum_torsion_np${ranks}
    COMMAND ${TORSHEAR_MPIEXEC} --oversubscribe -np ${ranks}
      $<TARGET_FILE:continuum_verification_tests>)
  set_tests_properties(continuum_torsion_np${ranks} PROPERTIES
    LABELS "verification;mpi"
    PROCESSORS ${ranks}
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
endforeach()
