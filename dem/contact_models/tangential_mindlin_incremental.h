#ifndef TORSHEAR_DEM_CONTACT_MODELS_TANGENTIAL_MINDLIN_INCREMENTAL_H
#define TORSHEAR_DEM_CONTACT_MODELS_TANGENTIAL_MINDLIN_INCREMENTAL_H

#include "dem/contact_models/kinematics.h"

#include <cmath>

namespace torshear::dem
{
  /**
   * @brief Mindlin no-slip tangential spring in incremental form: the
   * stored tangential force is rotated into the current tangent plane and
   * incremented by -k_t v_t dt with the current k_t = 8 G* a; Coulomb limit
   * on the force (docs/theory/contact_hertz_mindlin.md, eqs. 16-17; the
   * form of YADE's Law2_ScGeom_MindlinPhys_Mindlin and Kratos).
   */
  struct MindlinIncrementalTangential
  {
    static constexpr const char *name = "mindlin_incremental";
    static constexpr const char *reference =
      "Mindlin (1949); incremental form as YADE/Kratos";

    struct Params
    {
      double g_star;   ///< effective shear modulus G* [Pa]
      double friction; ///< mu [-]
    };
    struct History
    {
      double sx, sy, sz; ///< elastic tangential force on i [N]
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

    static double stiffness(const Params &p, const double overlap,
                            const double r_star) noexcept
    {
      return 8.0 * p.g_star * std::sqrt(r_star * overlap);
    }

    static TangentialResult evaluate(const Params &p, const Kinematics &k,
                                     const double kt, const double normal_force,
                                     const double damping, History &h,
                                     const double dt) noexcept
    {
      // eq. (16): rotate the old force into the tangent plane (magnitude
      // kept), then add the increment.
      const double old_magnitude =
        std::sqrt(h.sx * h.sx + h.sy * h.sy + h.sz * h.sz);
      double fx = h.sx, fy = h.sy, fz = h.sz;
      const double fn = fx * k.nx + fy * k.ny + fz * k.nz;
      fx -= fn * k.nx;
      fy -= fn * k.ny;
      fz -= fn * k.nz;
      const double projected = std::sqrt(fx * fx + fy * fy + fz * fz);
      if (projected > 0.0)
        {
          const double scale = old_magnitude / projected;
          fx *= scale;
          fy *= scale;
          fz *= scale;
        }
      fx -= kt * k.vtx * dt;
      fy -= kt * k.vty * dt;
      fz -= kt * k.vtz * dt;
      const double magnitude = std::sqrt(fx * fx + fy * fy + fz * fz);
      const double limit = p.friction * std::fabs(normal_force);
      TangentialResult r{0.0, 0.0, 0.0, 0.0, 0.0};
      if (magnitude > limit)
        {
          // eq. (17): sliding on the Coulomb cone, no dashpot
          if (magnitude > 0.0)
            {
              const double ratio = limit / magnitude;
              r.dissipated_energy =
                kt > 0.0 ? limit * (magnitude - limit) / kt : 0.0;
              fx *= ratio;
              fy *= ratio;
              fz *= ratio;
            }
          h.sx = fx;
          h.sy = fy;
          h.sz = fz;
        }
      else
        {
          h.sx = fx;
          h.sy = fy;
          h.sz = fz;
          fx -= damping * k.vtx;
          fy -= damping * k.vty;
          fz -= damping * k.vtz;
          r.dissipated_energy =
            damping * (k.vtx * k.vtx + k.vty * k.vty + k.vtz * k.vtz) * dt;
        }
      r.fx = fx;
      r.fy = fy;
      r.fz = fz;
      r.elastic_energy =
        kt > 0.0 ? 0.5 * (h.sx * h.sx + h.sy * h.sy + h.sz * h.sz) / kt : 0.0;
      return r;
    }
  };
} // namespace torshear::dem

#endif
