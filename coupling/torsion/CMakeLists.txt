# torshear_torsion: the end-to-end torsional shear test (run, results,
# profiles, settle check, the continuum reference alongside). Includes
# specimen, dem, fem, analysis and common.
add_library(torshear_torsion
  continuum_report.cc
  torsion_results.cc
  continuum_alongside.cc
  profile_report.cc
  profile_lockin.cc
  torsion_run.cc
  settle_check.cc
  fe_cap.cc
)
torshear_setup_target(torshear_torsion)
target_link_libraries(torshear_torsion torshear_exchange torshear_specimen torshear_fem
  torshear_analysis torshear_common)
torshear_install_library(torshear_torsion)
