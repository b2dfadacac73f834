add_library(torshear_coupling
  hysteresis_loops.cc
  loop_smoothing.cc
  degradation_models.cc
  curve_fit.cc
  lab_data.cc
  curve_comparison.cc
  curves_parameters.cc
  curves_report.cc
  continuum_report.cc
  torsion_results.cc
)
torshear_setup_target(torshear_coupling)
target_link_libraries(torshear_coupling torshear_fem torshear_dem)
