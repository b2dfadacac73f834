#include "coupling/gap/measurement_chain.h"

#include "common/errors.h"

#include <cmath>
#include <string>

namespace torshear::gap
{
  namespace
  {
    void require(const bool ok, const std::string &name, const double value,
                 const std::string &range)
    {
      if (!ok)
        throw InputError("'" + name + "' = " + std::to_string(value) +
                         " is outside " + range + ".");
    }
  } // namespace

  void MeasurementChain::validate() const
  {
    require(membrane_shear_stiffness >= 0.0 && membrane_shear_stiffness < 1e9,
            "membrane shear stiffness", membrane_shear_stiffness,
            "[0, 1e9) N/m");
    require(compliance_ratio >= 0.0 && compliance_ratio <= 10.0,
            "compliance ratio", compliance_ratio, "[0, 10]");
    require(compliance_ratio == 0.0 || reference_modulus > 0.0,
            "reference modulus", reference_modulus,
            "(0, inf) Pa when the compliance ratio is positive");
    require(strain_radius_ratio > 0.0 && strain_radius_ratio <= 1.0,
            "strain radius ratio", strain_radius_ratio, "(0, 1]");
    require(recorded_radius_ratio > 0.0 && recorded_radius_ratio <= 1.0,
            "recorded radius ratio", recorded_radius_ratio, "(0, 1]");
    require(radius > 0.0, "radius", radius, "(0, inf) m");
  }

  coupling::TwistSeries
  apply_measurement_chain(const coupling::TwistSeries &soil,
                          const MeasurementChain &c)
  {
    c.validate();
    coupling::TwistSeries s = soil;
    const double r = c.recorded_radius_ratio * c.radius;
    const double polar_moment = 0.5 * M_PI * std::pow(c.radius, 4);
    // the membrane tube in parallel: same twist, its torque added at the cap
    const double membrane_modulus = 4.0 * c.membrane_shear_stiffness / c.radius;
    // the spring in series: the drive's twist is read
    const double compliance =
      c.compliance_ratio > 0.0 ? c.compliance_ratio / c.reference_modulus : 0.0;
    const double scale = c.strain_radius_ratio / c.recorded_radius_ratio;
    for (std::size_t k = 0; k < s.time.size(); ++k)
      {
        const double tau_membrane = membrane_modulus * s.gamma[k];
        s.tau[k] += tau_membrane;
        s.top[k] += tau_membrane * polar_moment / r;
        s.gamma[k] += compliance * s.tau[k];
        s.gamma[k] *= scale;
        s.tau[k] *= scale;
      }
    return s;
  }
} // namespace torshear::gap
