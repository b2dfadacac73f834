#ifndef TORSHEAR_COUPLING_ANALYSIS_PROFILE_METRICS_H
#define TORSHEAR_COUPLING_ANALYSIS_PROFILE_METRICS_H

#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief What the study read off the profiles of one amplitude. */
  struct ProfileMetrics
  {
    double linearity_r2 = 0.0; ///< R^2 of a line through twist(z) [-]
    double band_height = 0.0;  ///< twist band: H - z_10 [m]
    double torque_ratio = 0.0; ///< T(0.8 R) / T(R) at mid-height [-]
  };

  /** @brief R^2 of the least-squares line y(x) [-] (1 for a line). */
  double linear_r2(const std::vector<double> &x, const std::vector<double> &y);

  /**
   * @brief Height of the twist band: H - z_10, z_10 the lowest height at
   * which the twist (profile from the base up, linear interpolation)
   * reaches `fraction` of the top strip's twist [m] (the soil below barely
   * turns). H if the twist is of one sign from the bottom strip on.
   */
  double twist_band_height(const std::vector<double> &z,
                           const std::vector<double> &twist, double height,
                           double fraction = 0.1);

  /** @brief T(r_k) / T(r_last) at r_k closest to `r` [-]. */
  double torque_fraction(const std::vector<double> &r,
                         const std::vector<double> &t, double at);

  /**
   * @brief The metrics from profile_<k>.csv and cumulative_torque_<k>.csv
   * in `directory` (dem/specimen/torsion_test.h); NaN where a file is missing.
   */
  ProfileMetrics read_profile_metrics(const std::string &directory,
                                      unsigned int k, double height,
                                      double radius);

  /**
   * @brief Columns `names` of a CSV table (common/csv_table.h): empty
   * columns when the file does not exist; InputError naming the file, line
   * and column for a missing column or a cell that is not a number.
   */
  std::vector<std::vector<double>>
  read_columns(const std::string &file, const std::vector<std::string> &names);
} // namespace torshear::coupling

#endif
