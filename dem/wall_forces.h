#ifndef TORSHEAR_DEM_WALL_FORCES_H
#define TORSHEAR_DEM_WALL_FORCES_H

#include "dem/contact_record.h"
#include "dem/contact_tally.h"
#include "dem/force_accumulator.h"
#include "dem/history_slots.h"
#include "dem/index_partition.h"
#include "dem/particle_arrays.h"
#include "dem/walls/wall_history.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace torshear::dem
{
  /**
   * @brief Kinematics of particle i touching a wall at distance dist < r_i
   * along the outward normal already in kin (the wall a partner of infinite
   * radius and mass); returns the contact point in c [m].
   */
  template <class Wall>
  inline void wall_kinematics(const Wall &wall, const ParticleArrays &p,
                              const unsigned int i, const double dist,
                              Kinematics &kin, double c[3])
  {
    const double ri = p.radius[i];
    kin.overlap = ri - dist;
    kin.r_star = ri;
    kin.m_star = p.mass[i];
    // lever arm r - delta/2 as LIGGGHTS (surface_model_default.h)
    kin.lever_i = ri - 0.5 * kin.overlap;
    kin.lever_j = 0.0;
    double uwx, uwy, uwz;
    c[0] = p.x[i] - dist * kin.nx;
    c[1] = p.y[i] - dist * kin.ny;
    c[2] = p.z[i] - dist * kin.nz;
    wall.velocity_at(c[0], c[1], c[2], uwx, uwy, uwz);
    const double ax = kin.lever_i * p.wx[i], ay = kin.lever_i * p.wy[i],
                 az = kin.lever_i * p.wz[i];
    const double rvx = p.vx[i] - uwx - (ay * kin.nz - az * kin.ny);
    const double rvy = p.vy[i] - uwy - (az * kin.nx - ax * kin.nz);
    const double rvz = p.vz[i] - uwz - (ax * kin.ny - ay * kin.nx);
    const double vn = rvx * kin.nx + rvy * kin.ny + rvz * kin.nz;
    kin.normal_velocity = vn;
    kin.vtx = rvx - vn * kin.nx;
    kin.vty = rvy - vn * kin.ny;
    kin.vtz = rvz - vn * kin.nz;
    kin.wrx = p.wx[i];
    kin.wry = p.wy[i];
    kin.wrz = p.wz[i];
  }

  namespace internal
  {
    /** Sums of one partition of a wall's contacts (then of all, in order). */
    struct WallTotals
    {
      double elastic = 0.0, dissipated = 0.0; ///< [J]
      double wall_force[3] = {0.0, 0.0, 0.0}; ///< on the wall [N]
      double worst = 0.0;                     ///< max delta / r_i [-]
      unsigned long long n_contacts = 0;

      void add(const WallTotals &o)
      {
        elastic += o.elastic;
        dissipated += o.dissipated;
        for (unsigned int c = 0; c < 3; ++c)
          wall_force[c] += o.wall_force[c];
        worst = std::max(worst, o.worst);
        n_contacts += o.n_contacts;
      }
    };
  } // namespace internal

  /** The first particle whose overlap ratio with @p wall reaches @p worst. */
  template <class Wall>
  unsigned int first_overlapping(const Wall &wall, const ParticleArrays &p,
                                 const double worst)
  {
    for (unsigned int i = 0; i < p.n_local; ++i)
      {
        double ux, uy, uz;
        const double dist = wall.distance(p.x[i], p.y[i], p.z[i], ux, uy, uz);
        if ((p.radius[i] - dist) / p.radius[i] >= worst)
          return i;
      }
    return 0;
  }

  /**
   * @brief Contacts of every particle with one wall through the same law as
   * particle-particle contacts: the wall is a partner of infinite radius
   * and mass (R* = r_i, m* = m_i). Each particle writes only its own
   * accumulators, so the loop needs no buffers; the totals (wall force,
   * energies) are summed per partition of the particles (partition_range)
   * and then in partition order, the same whatever the threads.
   * @param[in] params per particle material: params[type] for this wall
   * @param[in] n_parts partitions of the totals (as the pair loop's)
   * @param[out] wall_force total force of the particles on the wall [N]
   */
  template <class Law, class Wall>
  void
  accumulate_wall_forces(const std::vector<typename Law::Params> &params,
                         const Wall &wall, ParticleArrays &p, WallHistory &h,
                         const double dt, const unsigned int n_threads,
                         const unsigned int n_parts, ContactTally &tally,
                         double wall_force[3], const double overlap_limit = 1.0)
  {
    std::vector<internal::WallTotals> totals(n_parts);
    const HistorySlots history(h);
    const ForceSlice forces{p.fx.data(), p.fy.data(), p.fz.data(),
                            p.tx.data(), p.ty.data(), p.tz.data()};
    for_each_partition(
      p.n_local, n_parts, n_threads,
      [&](const unsigned int part, const IndexRange range) {
        internal::WallTotals local;
        for (unsigned int i = range.begin; i < range.end; ++i)
          {
            const double ri = p.radius[i];
            Kinematics kin{};
            const bool near = wall.may_touch(p.x[i], p.y[i], p.z[i], ri);
            const double dist = near ? wall.distance(p.x[i], p.y[i], p.z[i],
                                                     kin.nx, kin.ny, kin.nz) :
                                       ri;
            if (dist >= ri)
              {
                history.release(i);
                continue;
              }
            history.touching[i] = 1;
            double contact_point[3];
            wall_kinematics(wall, p, i, dist, kin, contact_point);
            auto hist = history.load<typename Law::History>(i);
            const PairForce f = Law::evaluate(params[p.type[i]], kin, hist, dt);
            history.store(i, hist);
            forces.add(i, f.fx, f.fy, f.fz, f.tix, f.tiy, f.tiz);
            local.wall_force[0] -= f.fx;
            local.wall_force[1] -= f.fy;
            local.wall_force[2] -= f.fz;
            local.elastic += f.elastic_energy;
            local.dissipated += f.dissipated_energy;
            ++local.n_contacts;
            local.worst = std::max(local.worst, kin.overlap / ri);
          }
        totals[part] = local;
      });
    internal::WallTotals sum;
    for (unsigned int part = 0; part < n_parts; ++part)
      sum.add(totals[part]);
    // the offending particle is only needed when the watchdog trips (rare)
    const unsigned int worst_i =
      sum.worst > overlap_limit ? first_overlapping(wall, p, sum.worst) : 0;
    ContactTally t;
    t.elastic_energy = sum.elastic;
    t.dissipated_energy = sum.dissipated;
    t.n_contacts = sum.n_contacts;
    t.worst_overlap_ratio = sum.worst;
    t.worst_i = worst_i;
    t.worst_j = worst_i;
    tally.add(t);
    for (unsigned int c = 0; c < 3; ++c)
      wall_force[c] += sum.wall_force[c];
  }

  /** @brief Partner id of wall contacts in ContactRecord (no particle). */
  constexpr std::uint64_t wall_partner_id = ~std::uint64_t(0);

  /**
   * @brief Observer: the force of every particle touching the wall,
   * evaluated by the same law on copies of the history (serial, outside the
   * time loop). id_j is wall_partner_id; the partner "centre" is the
   * nearest point of the wall surface.
   */
  template <class Law, class Wall>
  void collect_wall_forces(const std::vector<typename Law::Params> &params,
                           const Wall &wall, const ParticleArrays &p,
                           const WallHistory &h, const double dt,
                           std::vector<ContactRecord> &out)
  {
    for (unsigned int i = 0; i < p.n_local; ++i)
      {
        Kinematics kin{};
        if (!wall.may_touch(p.x[i], p.y[i], p.z[i], p.radius[i]))
          continue;
        const double dist =
          wall.distance(p.x[i], p.y[i], p.z[i], kin.nx, kin.ny, kin.nz);
        if (dist >= p.radius[i])
          continue;
        double c[3];
        wall_kinematics(wall, p, i, dist, kin, c);
        // zero-length increment: the stored history is reproduced
        typename Law::History hist{{h.spring_x[i], h.spring_y[i],
                                    h.spring_z[i]},
                                   {h.roll_x[i], h.roll_y[i], h.roll_z[i]}};
        const PairForce f =
          Law::evaluate(params[p.type[i]], kin, hist, 0.0 * dt);
        ContactRecord r;
        r.id_i = p.id[i];
        r.id_j = wall_partner_id;
        r.fx = f.fx;
        r.fy = f.fy;
        r.fz = f.fz;
        // the contact point at the centre of the overlap, as for pairs
        r.cx = p.x[i] - kin.lever_i * kin.nx;
        r.cy = p.y[i] - kin.lever_i * kin.ny;
        r.cz = p.z[i] - kin.lever_i * kin.nz;
        r.xj = c[0]; // the wall's surface point
        r.yj = c[1];
        r.zj = c[2];
        r.xi = p.x[i];
        r.yi = p.y[i];
        r.zi = p.z[i];
        r.tiz = f.tiz;
        r.tjz = 0.0;
        out.push_back(r);
      }
  }
} // namespace torshear::dem

#endif
