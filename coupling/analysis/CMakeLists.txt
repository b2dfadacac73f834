# torshear_analysis: hysteresis loops, smoothing, response quality,
# degradation models, curve fits, lab data, curve comparison, profile
# metrics, the lab-curves report. Includes common only.
add_library(torshear_analysis
  hysteresis_loops.cc
  loop_smoothing.cc
  degradation_models.cc
  curve_fit.cc
  lab_data.cc
  curve_comparison.cc
  curves_parameters.cc
  curves_report.cc
  profile_metrics.cc
  response_quality.cc
)
torshear_setup_target(torshear_analysis)
target_link_libraries(torshear_analysis torshear_common)
torshear_install_library(torshear_analysis)
