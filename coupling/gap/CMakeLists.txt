# torshear_gap (namespace torshear::gap): the sim-to-real gap diagnosis
# (effects, metric, attribution, twins, identifiability, emulation error,
# model runner, parameters, run, report, measurement chain). Includes
# torsion and everything below it.
add_library(torshear_gap
  measurement_chain.cc
  effects.cc
  metric.cc
  attribution.cc
  twins.cc
  emulation_error.cc
  identifiability.cc
  parameters.cc
  model_runner.cc
  run_support.cc
  run_stages.cc
  run_twins.cc
  run.cc
  report_helpers.cc
  report_sections.cc
  report_twins.cc
  report.cc
)
torshear_setup_target(torshear_gap)
target_link_libraries(torshear_gap torshear_torsion torshear_analysis
  torshear_common)
torshear_install_library(torshear_gap)
