#ifndef TORSHEAR_DEM_CONTACT_LAW_H
#define TORSHEAR_DEM_CONTACT_LAW_H

#include "dem/contact_models/kinematics.h"
#include "dem/material_table.h"

#include <algorithm>
#include <string>
#include <vector>

namespace torshear::dem
{
  /**
   * @brief A contact law composed at compile time from four policies
   * (docs/theory/contact_hertz_mindlin.md, section 3). Data flows only
   * through return values: the normal force and stiffness go to the
   * tangential and rolling policies explicitly.
   */
  template <class Normal, class Damping, class Tangential, class Rolling>
  struct ContactLaw
  {
    using NormalPolicy = Normal;
    using DampingPolicy = Damping;
    using TangentialPolicy = Tangential;
    using RollingPolicy = Rolling;

    struct Params
    {
      typename Normal::Params n;
      typename Damping::Params d;
      typename Tangential::Params t;
      typename Rolling::Params r;
      /// lower bound of the total normal force: -huge (LIGGGHTS default,
      /// attraction allowed while overlapping) or 0 (no tension) [N]
      double normal_force_floor;
      /// 1 with a tangential dashpot (LIGGGHTS default), 0 without [-]
      double tangential_damping;
    };

    struct History
    {
      typename Tangential::History t;
      typename Rolling::History r;
    };

    /** @brief Name as "normal/damping/tangential/rolling". */
    static std::string name()
    {
      return std::string(Normal::name) + "/" + Damping::name + "/" +
             Tangential::name + "/" + Rolling::name;
    }

    /** @brief Per-pair parameters from mixed material properties. */
    static Params make_params(const PairProperties &pp,
                              const bool allow_tension,
                              const bool tangential_damping)
    {
      return Params{{pp.e_star},
                    {pp.beta},
                    {pp.g_star, pp.friction},
                    {pp.rolling_friction},
                    allow_tension ? -1.0e300 : 0.0,
                    tangential_damping ? 1.0 : 0.0};
    }

    /**
     * @brief True if some pair of the table is frictionless: the contact
     * loops then test each contact for it (evaluate<true>); a table without
     * one runs the loop without the test (evaluate<false>, a few per cent
     * faster on a frictional packing).
     */
    static bool any_frictionless(const std::vector<Params> &table) noexcept
    {
      return std::any_of(table.begin(), table.end(), [](const Params &p) {
        return Tangential::frictionless(p.t);
      });
    }

    /**
     * eq. (15): F = (F_n n + F_t); T_i = -a_i n x F_t + M_r.
     * @tparam may_skip test for a frictionless pair (any_frictionless); with
     * false the pair must not be frictionless (the policy then runs, with
     * the same numbers)
     */
    template <bool may_skip = true>
    static PairForce evaluate(const Params &p, const Kinematics &k, History &h,
                              const double dt) noexcept
    {
      const NormalResult nr = Normal::evaluate(p.n, k.overlap, k.r_star);
      const double gamma_n = Damping::coefficient(p.d, nr.stiffness, k.m_star);
      const double fn = std::max(nr.elastic_force - gamma_n * k.normal_velocity,
                                 p.normal_force_floor);
      // A zero Coulomb limit leaves no tangential force and no history
      // (what the spring's sliding rule gives; the membrane's contacts are
      // of this kind): its stiffness, dashpot and sliding rule are skipped.
      TangentialResult tr{0.0, 0.0, 0.0, 0.0, 0.0};
      if (may_skip && Tangential::frictionless(p.t))
        h.t = typename Tangential::History{};
      else
        {
          const double kt = Tangential::stiffness(p.t, k.overlap, k.r_star);
          const double gamma_t =
            p.tangential_damping * Damping::coefficient(p.d, kt, k.m_star);
          tr = Tangential::evaluate(p.t, k, kt, fn, gamma_t, h.t, dt);
        }
      const RollingResult rr =
        Rolling::evaluate(p.r, k, nr.elastic_force / k.overlap, fn, h.r, dt);

      const double cx = k.ny * tr.fz - k.nz * tr.fy;
      const double cy = k.nz * tr.fx - k.nx * tr.fz;
      const double cz = k.nx * tr.fy - k.ny * tr.fx;
      PairForce f;
      f.fx = fn * k.nx + tr.fx;
      f.fy = fn * k.ny + tr.fy;
      f.fz = fn * k.nz + tr.fz;
      f.tix = -k.lever_i * cx + rr.mx;
      f.tiy = -k.lever_i * cy + rr.my;
      f.tiz = -k.lever_i * cz + rr.mz;
      f.tjx = -k.lever_j * cx - rr.mx;
      f.tjy = -k.lever_j * cy - rr.my;
      f.tjz = -k.lever_j * cz - rr.mz;
      f.elastic_energy = nr.elastic_energy + tr.elastic_energy;
      f.dissipated_energy =
        gamma_n * k.normal_velocity * k.normal_velocity * dt +
        tr.dissipated_energy + rr.dissipated_energy;
      return f;
    }
  };
} // namespace torshear::dem

#endif
