#ifndef TORSHEAR_COUPLING_TORSION_TORSION_RESULTS_H
#define TORSHEAR_COUPLING_TORSION_TORSION_RESULTS_H

#include "coupling/analysis/curve_comparison.h"
#include "dem/specimen/torsion_test.h"

#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief G and D of one amplitude of the DEM test. */
  struct AmplitudeResult
  {
    double amplitude_percent = 0.0; ///< commanded [%]
    double gamma_percent = 0.0;     ///< measured single amplitude [%]
    double modulus = 0.0;           ///< secant G, mean of the cycles [Pa]
    double damping_percent = 0.0;   ///< D, mean of the cycles [%]
    double modulus_first = 0.0, damping_first_percent = 0.0;  ///< cycle 1
    std::vector<double> cycle_modulus, cycle_damping_percent; ///< each cycle
    double base_to_top_torque = 0.0; ///< in-phase torque amplitude ratio [-]
    /// in phase, the torque the cap passes to a coupled (FE) membrane over
    /// the torque it passes to the soil; NaN without one [-]
    double membrane_to_top_torque = 0.0;
    /// RMS of the torque off a steady periodic loop over the analysed
    /// cycles, over the fundamental's amplitude (response_quality.h) [-]
    double torque_unsteadiness = 0.0;
    double period = 0.0, transit_time = 0.0, inertial_number = 0.0;
    unsigned int n_cycles = 0;
  };

  /**
   * @brief The recorded twist as the analysis reads it (series.csv of
   * TwistRecorder: the interval means when present): gamma at the
   * representative radius [-], tau = r T_top / J_p [Pa], torques on the soil
   * from the cap's rigid body and from the base band [N m].
   */
  struct TwistSeries
  {
    std::vector<double> time, gamma, tau, top, base;
    /// the torque the cap passes to a coupled membrane, sampled at the
    /// rows; empty if none did (the tethered membrane) or an older file
    std::vector<double> membrane;
  };

  /** @brief Reads series.csv; InputError if it cannot be opened. */
  TwistSeries read_twist_series(const std::string &series_csv);

  /**
   * @brief Splits the recorded series (series.csv of TwistRecorder) by the
   * schedule and evaluates every cycle the lab way (eqs. of
   * docs/theory/hysteresis_analysis.md), each cycle on its periodic fit
   * of `harmonics` harmonics (0: the raw samples).
   */
  std::vector<AmplitudeResult>
  analyse_twist_series(const std::string &series_csv,
                       const std::vector<dem::TwistSegment> &segments,
                       unsigned int cycles, unsigned int harmonics = 0);

  /** @brief The same on a series in memory (`source` names it in logs). */
  std::vector<AmplitudeResult> analyse_twist_series(
    const TwistSeries &series, const std::vector<dem::TwistSegment> &segments,
    unsigned int cycles, unsigned int harmonics, const std::string &source);

  /**
   * @brief Small-strain shear modulus of a random isotropic pack of
   * Hertz-Mindlin spheres by effective medium theory (Walton 1987; Digby
   * 1981; science notes 3.7): rough (no-slip) contacts
   * G = (5 - 4 nu)/(5 (2 - nu)) [3 Z^2 phi^2 Gs^2 P / (2 pi^2 (1 - nu)^2)]^(1/3),
   * smooth contacts G = 3/5 K with K = (1/6)[3 phi^2 Z^2 P / (pi^4 B^2)]^(1/3),
   * B = (1/4 pi)(1/mu + 1/(mu + lambda)) [Pa].
   */
  double emt_shear_modulus(double phi, double z, double grain_shear_modulus,
                           double nu, double pressure, bool rough);

  /** @brief The DEM curve: G/G0 with G0 the smallest amplitude's G. */
  DegradationCurve dem_curve(const std::vector<AmplitudeResult> &r);

  /**
   * @brief Writes results.csv, comparison.csv and report.md into `out`
   * (the lab curve from `lab_csv`, test id and frequency), then the
   * figures with scripts/plot_run.py (if python3 with matplotlib exists).
   */
  void write_twist_report(
    const std::string &out, const std::vector<AmplitudeResult> &r,
    const dem::TorsionTestParameters &t, const std::string &lab_csv,
    const std::string &specimen_summary, const std::string &script_dir,
    const std::string &extra_sections = "", unsigned int threads = 0);
} // namespace torshear::coupling

#endif
