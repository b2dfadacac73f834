#ifndef TORSHEAR_DEM_CONTACT_MODELS_NORMAL_HERTZ_H
#define TORSHEAR_DEM_CONTACT_MODELS_NORMAL_HERTZ_H

#include "dem/contact_models/kinematics.h"

#include <cmath>

namespace torshear::dem
{
  /** @brief Hertz normal contact, docs/theory/contact_hertz_mindlin.md. */
  struct HertzNormal
  {
    static constexpr const char *name = "hertz";
    static constexpr const char *reference = "Hertz (1882); Johnson (1985)";

    struct Params
    {
      double e_star; ///< effective Young modulus Y* [Pa]
    };

    /** eq. (5): F = 4/3 Y* sqrt(R*) delta^(3/2); eq. (6): S_n = 2 Y* a */
    static NormalResult evaluate(const Params &p, const double overlap,
                                 const double r_star) noexcept
    {
      const double contact_radius = std::sqrt(r_star * overlap);
      const double force = (4.0 / 3.0) * p.e_star * contact_radius * overlap;
      return {force, 2.0 * p.e_star * contact_radius,
              (2.0 / 5.0) * force * overlap};
    }
  };
} // namespace torshear::dem

#endif
