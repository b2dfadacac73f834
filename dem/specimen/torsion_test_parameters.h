#ifndef TORSHEAR_DEM_SPECIMEN_TORSION_TEST_PARAMETERS_H
#define TORSHEAR_DEM_SPECIMEN_TORSION_TEST_PARAMETERS_H

#include "common/keywords.h"

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace torshear::dem
{
  /** @brief How the twist's period is chosen ('torsional test/loading'). */
  enum class LoadingRule
  {
    quasi_static, ///< period = period factor x the shear-wave transit time
    study_rate    ///< the study's rate law, theta0 sin(0.5 pi t / t0)
  };
  constexpr KeywordTable<LoadingRule, 2> loading_rule_keywords{
    {{LoadingRule::quasi_static, "quasi-static"},
     {LoadingRule::study_rate, "study rate"}}};

  /** @brief Which grains make a strip of the twist profile. */
  enum class StripMembership
  {
    start,  ///< those in it at the start of the test (Lagrangian)
    current ///< those in it now
  };
  constexpr KeywordTable<StripMembership, 2> strip_membership_keywords{
    {{StripMembership::start, "start"}, {StripMembership::current, "current"}}};

  /**
   * @brief The cyclic torsional shear test on a built specimen
   * ('torsional test' subsection; docs/theory/torsion_test.md).
   */
  struct TorsionTestParameters
  {
    std::vector<double> amplitudes_percent{1e-4, 4e-4, 1e-3, 4e-3, 1e-2, 4e-2};
    unsigned int cycles = 2;              ///< per amplitude [-]
    double settle_time = 0.015;           ///< at rest before the first [s]
    unsigned int conditioning_cycles = 0; ///< unanalysed, before the first [-]
    double rest_max_time = 0.0; ///< rest stage before the test, 0: none [s]
    double rest_drift_tolerance = 0.05; ///< its end: strip drift / theta0 [-]
    LoadingRule loading = LoadingRule::quasi_static;
    double period_factor = 20.0; ///< period / shear-wave transit time [-]
    double g0_estimate = 150e6;  ///< for the transit time [Pa]
    double reference_strain_percent = 0.05; ///< hyperbolic G(gamma) guess [%]
    double study_frequency = 0.1;           ///< f of the study's rate law [Hz]
    double representative_radius = 0.8;     ///< r / R for gamma [-]
    double record_interval = 2.0e-5;        ///< rows of series.csv [s]
    unsigned int torque_samples = 10;       ///< samples averaged per row [-]
    unsigned int loop_harmonics = 7;        ///< periodic fit of each cycle [-]
    double continuum_pressure_exponent = 0.5; ///< n of the continuum [-]
    unsigned int continuum_refinements = 3;   ///< its mesh [-]
    unsigned int profile_strips = 10;         ///< twist profile strips [-]
    StripMembership strip_membership = StripMembership::start;
    double strip_outlier_cut = 3.0; ///< scaled MADs; 0: every grain [-]
    std::string specimen_from;      ///< another case's output directory
    /// twist a specimen whose preparation did not come to rest (set by
    /// --accept-not-at-rest or a driver that checks it itself, not by the
    /// .prm)
    bool accept_not_at_rest = false;
    bool membrane_tangential_drag = false; ///< drag about the axis too
    std::string lab_data =
      "../data/lab/lab_tests.csv"; ///< relative to the .prm
    std::string lab_test = "TS1-100-01";
    double lab_frequency = 0.1; ///< [Hz]

    static void declare(dealii::ParameterHandler &prm);
    /** @brief Reads the entries, then validate(). */
    void parse(dealii::ParameterHandler &prm);

    /**
     * @brief The checks beyond one entry's pattern: amplitudes increasing,
     * the outlier cut 0 or at least 2. InputError naming the entry, its
     * value and the allowed values.
     */
    void validate() const;
  };
} // namespace torshear::dem

#endif
