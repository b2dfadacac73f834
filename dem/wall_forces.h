#ifndef TORSHEAR_DEM_WALL_FORCES_H
#define TORSHEAR_DEM_WALL_FORCES_H

#include "dem/contact_record.h"
#include "dem/contact_tally.h"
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
    const unsigned int n = p.n_local;
    // per partition: elastic, dissipated, wall force x, y, z, worst ratio
    constexpr unsigned int n_sums = 6;
    std::vector<double> sums(n_sums * n_parts, 0.0);
    std::vector<unsigned long long> counts(n_parts, 0);
    for_each_partition(
      n, n_parts, n_threads,
      [&](const unsigned int part, const IndexRange range) {
        double elastic = 0.0, dissipated = 0.0, wfx = 0.0, wfy = 0.0, wfz = 0.0,
               worst = 0.0;
        unsigned long long n_contacts = 0;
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
                if (h.touching[i])
                  {
                    h.spring_x[i] = h.spring_y[i] = h.spring_z[i] = 0.0;
                    h.roll_x[i] = h.roll_y[i] = h.roll_z[i] = 0.0;
                    h.touching[i] = 0;
                  }
                continue;
              }
            h.touching[i] = 1;
            double contact_point[3];
            wall_kinematics(wall, p, i, dist, kin, contact_point);
            typename Law::History hist{{h.spring_x[i], h.spring_y[i],
                                        h.spring_z[i]},
                                       {h.roll_x[i], h.roll_y[i], h.roll_z[i]}};
            const PairForce f = Law::evaluate(params[p.type[i]], kin, hist, dt);
            h.spring_x[i] = hist.t.sx;
            h.spring_y[i] = hist.t.sy;
            h.spring_z[i] = hist.t.sz;
            h.roll_x[i] = hist.r.mx;
            h.roll_y[i] = hist.r.my;
            h.roll_z[i] = hist.r.mz;
            p.fx[i] += f.fx;
            p.fy[i] += f.fy;
            p.fz[i] += f.fz;
            p.tx[i] += f.tix;
            p.ty[i] += f.tiy;
            p.tz[i] += f.tiz;
            wfx -= f.fx;
            wfy -= f.fy;
            wfz -= f.fz;
            elastic += f.elastic_energy;
            dissipated += f.dissipated_energy;
            ++n_contacts;
            worst = std::max(worst, kin.overlap / ri);
          }
        double *out = &sums[n_sums * part];
        out[0] = elastic;
        out[1] = dissipated;
        out[2] = wfx;
        out[3] = wfy;
        out[4] = wfz;
        out[5] = worst;
        counts[part] = n_contacts;
      });
    double elastic = 0.0, dissipated = 0.0, wfx = 0.0, wfy = 0.0, wfz = 0.0;
    double worst = 0.0;
    unsigned long long n_contacts = 0;
    for (unsigned int part = 0; part < n_parts; ++part)
      {
        const double *in = &sums[n_sums * part];
        elastic += in[0];
        dissipated += in[1];
        wfx += in[2];
        wfy += in[3];
        wfz += in[4];
        worst = std::max(worst, in[5]);
        n_contacts += counts[part];
      }
    // the offending particle is only needed when the watchdog trips (rare)
    unsigned int worst_i = 0;
    if (worst > overlap_limit)
      for (unsigned int i = 0; i < n; ++i)
        {
          double ux, uy, uz;
          const double dist = wall.distance(p.x[i], p.y[i], p.z[i], ux, uy, uz);
          if ((p.radius[i] - dist) / p.radius[i] >= worst)
            {
              worst_i = i;
              break;
            }
        }
    ContactTally t;
    t.elastic_energy = elastic;
    t.dissipated_energy = dissipated;
    t.n_contacts = n_contacts;
    t.worst_overlap_ratio = worst;
    t.worst_i = worst_i;
    t.worst_j = worst_i;
    tally.add(t);
    wall_force[0] += wfx;
    wall_force[1] += wfy;
    wall_force[2] += wfz;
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
