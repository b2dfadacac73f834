#ifndef TORSHEAR_COUPLING_TORSION_PROFILE_REPORT_H
#define TORSHEAR_COUPLING_TORSION_PROFILE_REPORT_H

#include "coupling/torsion/continuum_alongside.h"
#include "coupling/torsion/torsion_results.h"

#include <string>
#include <vector>

namespace torshear::coupling
{
  /**
   * @brief The profiles of a DEM twist run against the study and the
   * continuum reference: per amplitude the twist linearity R^2, the twist
   * band height, T(0.8 R)/T(R) (profile_<k>.csv, cumulative_torque_<k>.csv
   * in `directory`), and, when `continuum` is not empty, its profiles
   * (continuum_profile_<k>.csv) with the RMS difference of gamma(z) / gamma_nominal
   * between DEM and continuum at the DEM strips. Returns the report's
   * Markdown section; writes profiles.csv (the table).
   */
  std::string
  write_profile_section(const std::string &directory,
                        const std::vector<AmplitudeResult> &r,
                        const ContinuumAlongsideInput &in,
                        const std::vector<ContinuumProfile> &continuum);
} // namespace torshear::coupling

#endif
