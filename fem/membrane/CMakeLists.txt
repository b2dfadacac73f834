# The deal.II membrane (dim 2 in 3D): its surface mesh, the flat arrays of
# its explicit kernel, the St Venant-Kirchhoff membrane forces and the
# explicit time stepping (docs/theory/membrane.md).
add_library(torshear_membrane
  membrane_mesh.cc
  membrane_forces.cc
  explicit_membrane.cc
  membrane_output.cc
)
torshear_setup_target(torshear_membrane)
target_link_libraries(torshear_membrane torshear_common)
torshear_install_library(torshear_membrane)
