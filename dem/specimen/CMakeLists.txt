# torshear_specimen: the study's specimen on the particle core (geometry,
# builder, phases, measurements, rest, state, the torsion test and its
# observers). Includes dem and common.
add_library(torshear_specimen
  geometry.cc
  measurement.cc
  parameters.cc
  membrane_inputs.cc
  cap_inputs.cc
  builder.cc
  state.cc
  driver.cc
  rest.cc
  stage_record.cc
  torsion_test_parameters.cc
  torsion_test.cc
  boundary_torques.cc
  cached_inputs.cc
  attach_membrane.cc
)
torshear_setup_target(torshear_specimen)
target_link_libraries(torshear_specimen torshear_dem torshear_common)
torshear_install_library(torshear_specimen)
