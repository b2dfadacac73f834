#ifndef TORSHEAR_DEM_CONTACT_MODELS_DAMPING_VISCOELASTIC_H
#define TORSHEAR_DEM_CONTACT_MODELS_DAMPING_VISCOELASTIC_H

#include <cmath>

namespace torshear::dem
{
  /**
   * @brief Contact dashpots of LIGGGHTS' "hertz tangential history"
   * (docs/theory/contact_hertz_mindlin.md, eqs. 8-9):
   * gamma = -2 sqrt(5/6) beta sqrt(S m*), beta from the restitution.
   */
  struct ViscoelasticDamping
  {
    static constexpr const char *name = "viscoelastic";
    static constexpr const char *reference =
      "Tsuji et al. (1992); LIGGGHTS-PUBLIC normal_model_hertz.h";

    struct Params
    {
      double beta; ///< ln e / sqrt(ln^2 e + pi^2) [-], <= 0
    };

    /** @brief Dashpot coefficient for stiffness S [N/m] [N s/m]. */
    static double coefficient(const Params &p, const double stiffness,
                              const double m_star) noexcept
    {
      return -2.0 * std::sqrt(5.0 / 6.0) * p.beta *
             std::sqrt(stiffness * m_star);
    }
  };
} // namespace torshear::dem

#endif
