# torshear_dem: the particle core (arrays, law, neighbours, integration,
# walls, groups, checkpoint, snapshots). Includes common only.
add_library(torshear_dem
  particle_arrays.cc
  material_table.cc
  contact_law_registry.cc
  cell_grid.cc
  neighbor_list.cc
  force_accumulator.cc
  time_step.cc
  motion_group.cc
  velocity_verlet.cc
  dem_parameters.cc
  wall_motion_parameters.cc
  output_parameters.cc
  particle_io.cc
  particle_insertion.cc
  particle_grading.cc
  dem_solver.cc
  dem_attached_state.cc
  dem_checkpoint.cc
  series_file.cc
  dem_output.cc
  dem_snapshot.cc
  stop_request.cc
  stepping_loop.cc
  watchdog.cc
  energy_watchdog.cc
  hdf5_checks.cc
  dem_inputs_record.cc
)
torshear_setup_target(torshear_dem)
target_link_libraries(torshear_dem torshear_common)

add_subdirectory(specimen)
torshear_install_library(torshear_dem)
