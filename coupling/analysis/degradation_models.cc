#include "coupling/analysis/degradation_models.h"

#include <cmath>

namespace torshear::coupling
{
  double masing_damping_hyperbolic(const double gamma, const double gr)
  {
    // eq. (2), Darendeli's D_M,a=1 [%]
    return (100.0 / M_PI) * (4.0 * (gamma - gr * std::log((gamma + gr) / gr)) /
                               (gamma * gamma / (gamma + gr)) -
                             2.0);
  }

  double masing_damping(const double gamma, const double gr, const double a)
  {
    // eq. (3): c1 D + c2 D^2 + c3 D^3 with the a-dependent coefficients
    const double d = masing_damping_hyperbolic(gamma, gr);
    const double c1 = -1.1143 * a * a + 1.8618 * a + 0.2523;
    const double c2 = 0.0805 * a * a - 0.0710 * a - 0.0095;
    const double c3 = -0.0005 * a * a + 0.0002 * a + 0.0003;
    return c1 * d + c2 * d * d + c3 * d * d * d;
  }

  double ModifiedHyperbolic::modulus_ratio(const double gamma) const
  {
    return 1.0 / (1.0 + std::pow(gamma / reference_strain, curvature));
  }

  double ModifiedHyperbolic::damping_percent(const double gamma) const
  {
    // eq. (4)
    return scaling * std::pow(modulus_ratio(gamma), 0.1) *
             masing_damping(gamma, reference_strain, curvature) +
           damping_min;
  }

  ModifiedHyperbolic darendeli_parameters(const double pi, const double ocr,
                                          const double stress_ratio,
                                          const double frequency,
                                          const double n_cycles)
  {
    // phi_1 ... phi_12 of Darendeli (2001), science notes 3.2
    const double phi[13] = {0,      0.0352, 0.0010, 0.3246,  0.3483,
                            0.9190, 0.8005, 0.0129, -0.1069, -0.2889,
                            0.2919, 0.6329, -0.0057};
    ModifiedHyperbolic m;
    m.reference_strain = (phi[1] + phi[2] * pi * std::pow(ocr, phi[3])) *
                         std::pow(stress_ratio, phi[4]); // (5)
    m.curvature = phi[5];                                // (6)
    m.damping_min = (phi[6] + phi[7] * pi * std::pow(ocr, phi[8])) *
                    std::pow(stress_ratio, phi[9]) *
                    (1.0 + phi[10] * std::log(frequency)); // (7)
    m.scaling = phi[11] + phi[12] * std::log(n_cycles);    // (8)
    return m;
  }

  ModifiedHyperbolic menq_parameters(const double cu, const double d50,
                                     const double stress_ratio,
                                     const double n_cycles)
  {
    ModifiedHyperbolic m;
    m.reference_strain =
      0.12 * std::pow(cu, -0.6) *
      std::pow(stress_ratio, 0.5 * std::pow(cu, -0.15)); // (9)
    m.curvature = 0.86 + 0.1 * std::log10(stress_ratio); // (10)
    m.damping_min = 0.55 * std::pow(cu, 0.1) * std::pow(d50, -0.3) *
                    std::pow(stress_ratio, -0.08);     // (11)
    m.scaling = 0.6329 - 0.00566 * std::log(n_cycles); // (12)
    return m;
  }

  double HardinDrnevich::modulus_ratio(const double gamma) const
  {
    return 1.0 / (1.0 + gamma / reference_strain);
  }

  double HardinDrnevich::damping_percent(const double gamma) const
  {
    return damping_min + damping_max * (1.0 - modulus_ratio(gamma));
  }

  double masing_damping_closed_form(const double x)
  {
    return (4.0 / M_PI) * (1.0 + 1.0 / x) * (1.0 - std::log1p(x) / x) -
           2.0 / M_PI;
  }
} // namespace torshear::coupling
