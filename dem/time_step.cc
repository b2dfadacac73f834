#include "dem/time_step.h"

#include <cmath>

namespace torshear::dem
{
  double rayleigh_time_step(const double radius, const double young_modulus,
                            const double poisson_ratio, const double density)
  {
    const double shear_modulus = young_modulus / (2.0 * (1.0 + poisson_ratio));
    return M_PI * radius * std::sqrt(density / shear_modulus) /
           (0.1631 * poisson_ratio + 0.8766);
  }

  double hertz_contact_time(const double m_star, const double r_star,
                            const double e_star, const double impact_speed)
  {
    return 2.87 *
           std::pow(m_star * m_star / (r_star * e_star * e_star * impact_speed),
                    0.2);
  }
} // namespace torshear::dem
