#ifndef TORSHEAR_DEM_CONTACT_MODELS_TANGENTIAL_MINDLIN_H
#define TORSHEAR_DEM_CONTACT_MODELS_TANGENTIAL_MINDLIN_H

#include "dem/contact_models/kinematics.h"

#include <cmath>

namespace torshear::dem
{
  /**
   * @brief Mindlin no-slip tangential spring with history and Coulomb limit,
   * as LIGGGHTS' "tangential history" (docs/theory/contact_hertz_mindlin.md,
   * eqs. 10-14).
   */
  struct MindlinTangential
  {
    static constexpr const char *name = "mindlin";
    static constexpr const char *reference =
      "Mindlin (1949); LIGGGHTS-PUBLIC tangential_model_history.h";

    struct Params
    {
      double g_star;   ///< effective shear modulus G* [Pa]
      double friction; ///< Coulomb coefficient mu [-]
    };
    struct History
    {
      double sx, sy, sz; ///< accumulated tangential displacement xi [m]
    };

    /**
     * @brief True when the Coulomb limit mu |F_n| is zero whatever F_n: the
     * sliding rule then returns no force and a zero history, so the law
     * skips the policy.
     */
    static bool frictionless(const Params &p) noexcept
    {
      return p.friction == 0.0;
    }

    /** @brief Tangent stiffness k_t = 8 G* a, eq. (10) [N/m]. */
    static double stiffness(const Params &p, const double overlap,
                            const double r_star) noexcept
    {
      return 8.0 * p.g_star * std::sqrt(r_star * overlap);
    }

    /**
     * @param[in] normal_force total normal force (elastic + damping) [N]
     * @param[in] damping tangential dashpot coefficient gamma_t [N s/m]
     * @param[in,out] h the contact's tangential history
     */
    static TangentialResult evaluate(const Params &p, const Kinematics &k,
                                     const double kt, const double normal_force,
                                     const double damping, History &h,
                                     const double dt) noexcept
    {
      // eq. (11): increment, then project onto the current tangent plane.
      double sx = h.sx + k.vtx * dt;
      double sy = h.sy + k.vty * dt;
      double sz = h.sz + k.vtz * dt;
      const double sn = sx * k.nx + sy * k.ny + sz * k.nz;
      sx -= sn * k.nx;
      sy -= sn * k.ny;
      sz -= sn * k.nz;
      double fx = -kt * sx;
      double fy = -kt * sy;
      double fz = -kt * sz;
      const double xi2 = sx * sx + sy * sy + sz * sz;
      const double limit = p.friction * std::fabs(normal_force);
      TangentialResult r{0.0, 0.0, 0.0, 0.0, 0.0};
      if (kt * kt * xi2 > limit * limit) // |k_t xi| > mu |F_n|, no sqrt
        {
          // eq. (13): gross sliding, force on the Coulomb cone, no dashpot.
          const double spring_force = kt * std::sqrt(xi2);
          if (spring_force > 0.0)
            {
              const double ratio = limit / spring_force;
              r.dissipated_energy =
                limit * (spring_force - limit) / kt; // mu|Fn| * slip
              fx *= ratio;
              fy *= ratio;
              fz *= ratio;
              sx = -fx / kt;
              sy = -fy / kt;
              sz = -fz / kt;
            }
          else
            fx = fy = fz = 0.0;
        }
      else
        {
          // eq. (12): sticking, spring plus dashpot.
          fx -= damping * k.vtx;
          fy -= damping * k.vty;
          fz -= damping * k.vtz;
          r.dissipated_energy =
            damping * (k.vtx * k.vtx + k.vty * k.vty + k.vtz * k.vtz) * dt;
        }
      h.sx = sx;
      h.sy = sy;
      h.sz = sz;
      r.fx = fx;
      r.fy = fy;
      r.fz = fz;
      r.elastic_energy = 0.5 * kt * (sx * sx + sy * sy + sz * sz);
      return r;
    }
  };
} // namespace torshear::dem

#endif
