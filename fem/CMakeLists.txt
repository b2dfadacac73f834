add_library(torshear_fem
  fem_parameters.cc
  shear_stress_law.cc
  torsion_solver.cc
  torsion_postprocess.cc
  elastic_torsion_3d.cc
)
torshear_setup_target(torshear_fem)
target_link_libraries(torshear_fem torshear_common)
torshear_install_library(torshear_fem)
add_subdirectory(membrane)
