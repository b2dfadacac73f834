#include "coupling/gap/effects.h"

#include "common/errors.h"

#include <cmath>
#include <sstream>

namespace torshear::gap
{
  std::vector<std::string> effect_names()
  {
    return {"contact damping", "rolling resistance",   "contact stiffness",
            "loading rate",    "apparatus compliance", "membrane stiffness",
            "strain radius"};
  }

  std::vector<EffectSpec> effect_catalogue(const dem::DemParameters &base,
                                           const dem::TorsionTestParameters &tp,
                                           const unsigned int soil_type)
  {
    const auto &soil = base.materials.at(soil_type);
    const double e = soil.restitution, pf = tp.period_factor;
    std::vector<EffectSpec> c;
    c.push_back({"contact damping", "restitution e [-]", EffectLevel::dem, e, e,
                 std::max(e, 0.95), 3,
                 "D where the dashpot's share matters (fast loading: it "
                 "grows with frequency / contact frequency); at quasi-static "
                 "rates nearly nothing; G hardly"});
    c.push_back({"rolling resistance", "rolling friction mu_r [-] (epsd)",
                 EffectLevel::dem, soil.rolling_friction, soil.rolling_friction,
                 0.1, 3,
                 "G/G0 at medium and large strain (delays degradation), D "
                 "at large strain; G0 slightly"});
    c.push_back({"contact stiffness", "Young modulus factor [-] (roughness)",
                 EffectLevel::dem, 1.0, 0.25, 1.0, 3,
                 "G0 (Hertz: G0 ~ E^(2/3) at fixed pressure), gamma_r; D "
                 "little"});
    c.push_back({"loading rate", "period / shear-wave transit time [-]",
                 EffectLevel::dem, pf, pf, 3.0 * pf, 2,
                 "D (inertia and dashpot, falling with a slower drive), G at "
                 "large strain; quasi-static limit"});
    c.push_back({"apparatus compliance", "c = J_p G0 / (H k_b) [-]",
                 EffectLevel::measurement, 0.0, 0.0, 0.3, 21,
                 "G0 down by 1/(1 + c), G/G0 flattened (less so at low G); D "
                 "of an elastic spring none"});
    c.push_back({"membrane stiffness", "G_m t_m of a latex tube [N/m]",
                 EffectLevel::measurement, 0.0, 0.0, 2000.0, 21,
                 "G up by 4 G_m t_m / R (a larger share at large strain), D "
                 "down in proportion"});
    c.push_back({"strain radius", "r_eq / R of gamma and tau [-]",
                 EffectLevel::measurement, tp.representative_radius, 0.6, 1.0,
                 21,
                 "the strain axis (G/G0 and D curves shift in gamma); G and "
                 "D at a given loop unchanged"});
    return c;
  }

  const EffectSpec &find_effect(const std::vector<EffectSpec> &catalogue,
                                const std::string &name)
  {
    std::string known;
    for (const auto &e : catalogue)
      {
        if (e.name == name)
          return e;
        known += (known.empty() ? "" : ", ") + e.name;
      }
    throw InputError("effect '" + name + "' is not in the catalogue (" + known +
                     ").");
  }

  void apply_dem_effects(const EffectSettings &settings,
                         const unsigned int soil_type, dem::DemParameters &base,
                         dem::TorsionTestParameters &tp)
  {
    auto &soil = base.materials.at(soil_type);
    for (const auto &[name, value] : settings)
      if (name == "contact damping")
        soil.restitution = value;
      else if (name == "rolling resistance")
        {
          soil.rolling_friction = value;
          if (value > 0.0)
            base.law.rolling = "epsd";
        }
      else if (name == "contact stiffness")
        soil.young_modulus *= value;
      else if (name == "loading rate")
        tp.period_factor = value;
  }

  MeasurementChain measurement_chain_of(const EffectSettings &settings,
                                        const double radius,
                                        const double recorded_radius_ratio,
                                        const double reference_modulus)
  {
    MeasurementChain c;
    c.radius = radius;
    c.recorded_radius_ratio = recorded_radius_ratio;
    c.strain_radius_ratio = recorded_radius_ratio;
    c.reference_modulus = reference_modulus;
    for (const auto &[name, value] : settings)
      if (name == "apparatus compliance")
        c.compliance_ratio = value;
      else if (name == "membrane stiffness")
        c.membrane_shear_stiffness = value;
      else if (name == "strain radius")
        c.strain_radius_ratio = value;
    return c;
  }

  std::string dem_key(const EffectSettings &settings,
                      const std::vector<EffectSpec> &catalogue)
  {
    std::ostringstream key;
    for (const auto &[name, value] : settings)
      {
        const auto &e = find_effect(catalogue, name);
        if (e.level != EffectLevel::dem ||
            std::abs(value - e.baseline) <= 1e-12 * (1.0 + std::abs(value)))
          continue;
        if (!key.str().empty())
          key << "__";
        for (const char ch : name)
          key << (ch == ' ' ? '_' : ch);
        key << '=' << value;
      }
    return key.str().empty() ? "baseline" : key.str();
  }
} // namespace torshear::gap
