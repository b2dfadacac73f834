#ifndef TORSHEAR_DEM_CONTACT_MODELS_ROLLING_EPSD_H
#define TORSHEAR_DEM_CONTACT_MODELS_ROLLING_EPSD_H

#include "dem/contact_models/kinematics.h"

#include <cmath>

namespace torshear::dem
{
  /**
   * @brief Elastic-perfectly-plastic spring rolling resistance ("EPSD2"
   * of Ai et al. 2011 without dashpot), docs/theory/rolling_resistance.md,
   * eqs. (1)-(3): k_r = 2.25 k_n mu_r^2 R*^2, |M_r| <= mu_r R* |F_n|.
   */
  struct EpsdRolling
  {
    static constexpr const char *name = "epsd";
    static constexpr const char *reference =
      "Ai, Chen, Rotter & Ooi (2011), Powder Technol. 206:269";

    struct Params
    {
      double rolling_friction; ///< mu_r [-]
    };
    struct History
    {
      double mx, my, mz; ///< rolling torque on i [N m]
    };

    /**
     * @param[in] normal_stiffness secant normal stiffness F_n/delta [N/m]
     * @param[in] normal_force total normal force [N]
     */
    static RollingResult evaluate(const Params &p, const Kinematics &k,
                                  const double normal_stiffness,
                                  const double normal_force, History &h,
                                  const double dt) noexcept
    {
      // Relative rolling rotation increment, projected on the tangent plane.
      const double wn = k.wrx * k.nx + k.wry * k.ny + k.wrz * k.nz;
      const double dthx = (k.wrx - wn * k.nx) * dt;
      const double dthy = (k.wry - wn * k.ny) * dt;
      const double dthz = (k.wrz - wn * k.nz) * dt;
      const double mu_r_r = p.rolling_friction * k.r_star;
      const double kr = 2.25 * normal_stiffness * mu_r_r * mu_r_r;
      // Keep the stored torque in the tangent plane.
      const double mn = h.mx * k.nx + h.my * k.ny + h.mz * k.nz;
      double mx = h.mx - mn * k.nx - kr * dthx;
      double my = h.my - mn * k.ny - kr * dthy;
      double mz = h.mz - mn * k.nz - kr * dthz;
      const double magnitude = std::sqrt(mx * mx + my * my + mz * mz);
      const double limit = mu_r_r * std::fabs(normal_force);
      double dissipated = 0.0;
      if (magnitude > limit && magnitude > 0.0)
        {
          const double ratio = limit / magnitude;
          dissipated = kr > 0.0 ? limit * (magnitude - limit) / kr : 0.0;
          mx *= ratio;
          my *= ratio;
          mz *= ratio;
        }
      h.mx = mx;
      h.my = my;
      h.mz = mz;
      return {mx, my, mz, dissipated};
    }
  };
} // namespace torshear::dem

#endif
