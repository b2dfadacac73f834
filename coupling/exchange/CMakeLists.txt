# The DEM-FE exchange: spheres against the FE membrane (candidate search,
# contact forces to FE nodes through the shape functions) and the membrane
# stepped with the DEM.
add_library(torshear_exchange
  closest_point.cc
  membrane_contact.cc
  fe_membrane_body.cc
  specimen_membrane.cc
)
torshear_setup_target(torshear_exchange)
target_link_libraries(torshear_exchange torshear_membrane torshear_specimen torshear_dem
  torshear_common)
torshear_install_library(torshear_exchange)
