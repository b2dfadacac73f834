#ifndef TORSHEAR_COUPLING_GAP_EFFECTS_H
#define TORSHEAR_COUPLING_GAP_EFFECTS_H

#include "coupling/gap/measurement_chain.h"
#include "dem/dem_parameters.h"
#include "dem/specimen/torsion_test_parameters.h"

#include <map>
#include <string>
#include <vector>

namespace torshear::gap
{
  /** @brief Where an effect acts: in the DEM run or on its recorded series. */
  enum class EffectLevel
  {
    dem,        ///< a contact-law policy or loading parameter: a new run
    measurement ///< the apparatus or measurement definition: the series
  };

  /**
   * @brief One candidate effect of the gap diagnosis
   * (docs/theory/gap_diagnosis.md, table of effects): a model feature with
   * one parameter, its value in the baseline model and a plausible range.
   */
  struct EffectSpec
  {
    std::string name;      ///< .prm keyword, e.g. "contact damping"
    std::string parameter; ///< what the value is, with its unit
    EffectLevel level = EffectLevel::dem;
    double baseline = 0.0;        ///< the value of the baseline model
    double low = 0.0, high = 0.0; ///< plausible range
    unsigned int grid_points = 3; ///< runs over the range (dem level)
    std::string signature;        ///< what it should change, in words
  };

  /** @brief Effect name -> value; an absent effect keeps its baseline. */
  using EffectSettings = std::map<std::string, double>;

  /** @brief Names of every effect of the catalogue, in catalogue order. */
  std::vector<std::string> effect_names();

  /**
   * @brief The catalogue with the baselines of a case (its restitution,
   * period factor, representative radius; no rolling resistance, full
   * stiffness, no compliance, no membrane stiffness) and default ranges.
   */
  std::vector<EffectSpec> effect_catalogue(const dem::DemParameters &base,
                                           const dem::TorsionTestParameters &tp,
                                           unsigned int soil_type);

  /** @brief The spec of `name`; InputError listing the names if unknown. */
  const EffectSpec &find_effect(const std::vector<EffectSpec> &catalogue,
                                const std::string &name);

  /**
   * @brief The DEM-level effects of `settings` applied to a case: contact
   * damping = restitution of the soil (and of the cap, a copy of it);
   * rolling resistance = epsd rolling with mu_r on the soil; contact
   * stiffness = the soil's Young modulus times the factor; loading rate =
   * the period factor. Measurement-level entries are ignored here.
   */
  void apply_dem_effects(const EffectSettings &settings, unsigned int soil_type,
                         dem::DemParameters &base,
                         dem::TorsionTestParameters &tp);

  /**
   * @brief The measurement chain of `settings` (membrane stiffness,
   * apparatus compliance, strain radius) for a specimen of radius R whose
   * series was recorded at r/R = recorded_radius_ratio; G_ref fixes the
   * compliance spring (the baseline's small-strain G).
   */
  MeasurementChain measurement_chain_of(const EffectSettings &settings,
                                        double radius,
                                        double recorded_radius_ratio,
                                        double reference_modulus);

  /** @brief The DEM-level part of `settings` as a file-name key. */
  std::string dem_key(const EffectSettings &settings,
                      const std::vector<EffectSpec> &catalogue);
} // namespace torshear::gap

#endif
