#ifndef TORSHEAR_DEM_PAIR_FORCES_H
#define TORSHEAR_DEM_PAIR_FORCES_H

#include "dem/contact_record.h"
#include "dem/contact_tally.h"
#include "dem/force_accumulator.h"
#include "dem/index_partition.h"
#include "dem/neighbor_list.h"
#include "dem/pair_kinematics.h"
#include "dem/particle_arrays.h"

#include <cmath>
#include <type_traits>
#include <vector>

namespace torshear::dem
{
  /**
   * @brief The particle-particle contact loop for one law, chosen at compile
   * time (no virtual call or model branch per contact). The particles are
   * cut into the accumulator's partitions (partition_range); partition k
   * writes into slice k, so the sums do not depend on how many threads run
   * the partitions.
   * @param[in] table dense n_types x n_types table of Law::Params
   * @param[in] n_threads threads to use (at most the partitions are busy)
   */
  template <class Law>
  void accumulate_pair_forces(const std::vector<typename Law::Params> &table,
                              const unsigned int n_types,
                              const ParticleArrays &p, NeighborList &nl,
                              const double dt, const ForceAccumulator &acc,
                              const unsigned int n_threads, ContactTally &tally)
  {
    const unsigned int n = p.size();
    const unsigned int n_parts = acc.n_partitions();
    std::vector<ContactTally> tallies(n_parts);
    const double *x = p.x.data(), *y = p.y.data(), *z = p.z.data();
    const double *rad = p.radius.data();
    const std::uint16_t *type = p.type.data();
    const std::uint32_t *first = nl.first.data();
    const std::uint32_t *partner = nl.partner.data();
    double *sx = nl.spring_x.data(), *sy = nl.spring_y.data(),
           *sz = nl.spring_z.data();
    double *rx = nl.roll_x.data(), *ry = nl.roll_y.data(),
           *rz = nl.roll_z.data();
    std::uint8_t *touching = nl.touching.data();

    // the loop with the frictionless test only where the table needs it
    const auto loop = [&](auto may_skip) {
      for_each_partition(
        n, n_parts, n_threads,
        [&](const unsigned int part, const IndexRange range) {
          const ForceSlice s = acc.slice(part);
          ContactTally local;
          for (unsigned int i = range.begin; i < range.end; ++i)
            {
              const double xi = x[i], yi = y[i], zi = z[i], ri = rad[i];
              const typename Law::Params *row = &table[type[i] * n_types];
              double fxi = 0.0, fyi = 0.0, fzi = 0.0;
              double txi = 0.0, tyi = 0.0, tzi = 0.0;
              for (std::uint32_t k = first[i]; k < first[i + 1]; ++k)
                {
                  const std::uint32_t j = partner[k];
                  const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
                  const double d2 = dx * dx + dy * dy + dz * dz;
                  const double rsum = ri + rad[j];
                  if (d2 >= rsum * rsum)
                    {
                      if (touching[k])
                        {
                          sx[k] = sy[k] = sz[k] = 0.0;
                          rx[k] = ry[k] = rz[k] = 0.0;
                          touching[k] = 0;
                        }
                      continue;
                    }
                  touching[k] = 1;
                  const Kinematics kin =
                    pair_kinematics(p, i, j, dx, dy, dz, d2, rsum);

                  typename Law::History h{{sx[k], sy[k], sz[k]},
                                          {rx[k], ry[k], rz[k]}};
                  const PairForce f =
                    Law::template evaluate<decltype(may_skip)::value>(
                      row[type[j]], kin, h, dt);
                  sx[k] = h.t.sx;
                  sy[k] = h.t.sy;
                  sz[k] = h.t.sz;
                  rx[k] = h.r.mx;
                  ry[k] = h.r.my;
                  rz[k] = h.r.mz;

                  fxi += f.fx;
                  fyi += f.fy;
                  fzi += f.fz;
                  txi += f.tix;
                  tyi += f.tiy;
                  tzi += f.tiz;
                  s.fx[j] -= f.fx;
                  s.fy[j] -= f.fy;
                  s.fz[j] -= f.fz;
                  s.tx[j] += f.tjx;
                  s.ty[j] += f.tjy;
                  s.tz[j] += f.tjz;

                  local.elastic_energy += f.elastic_energy;
                  local.dissipated_energy += f.dissipated_energy;
                  ++local.n_contacts;
                  const double min_radius = ri < rad[j] ? ri : rad[j];
                  if (kin.overlap > local.worst_overlap_ratio * min_radius)
                    {
                      local.worst_overlap_ratio = kin.overlap / min_radius;
                      local.worst_i = i;
                      local.worst_j = j;
                    }
                }
              s.fx[i] += fxi;
              s.fy[i] += fyi;
              s.fz[i] += fzi;
              s.tx[i] += txi;
              s.ty[i] += tyi;
              s.tz[i] += tzi;
            }
          tallies[part] = local;
        });
    };
    if (Law::any_frictionless(table))
      loop(std::true_type{});
    else
      loop(std::false_type{});
    for (const ContactTally &c : tallies)
      tally.add(c);
  }

  /**
   * @brief Observer: visits the touching pairs (i, j) of the neighbour list
   * for which select(i, j) holds, with their kinematics and the force of the
   * same law evaluated on copies of the history (serial, outside the time
   * loop; nothing is modified). select runs before any geometry, so a cheap
   * filter keeps a partial sweep cheap.
   */
  template <class Law, class Select, class Visit>
  void visit_touching_pairs(const std::vector<typename Law::Params> &table,
                            const unsigned int n_types, const ParticleArrays &p,
                            const NeighborList &nl, const double dt,
                            Select &&select, Visit &&visit)
  {
    for (unsigned int i = 0; i < p.size(); ++i)
      for (std::uint32_t k = nl.first[i]; k < nl.first[i + 1]; ++k)
        {
          const std::uint32_t j = nl.partner[k];
          if (!select(i, j))
            continue;
          const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j],
                       dz = p.z[i] - p.z[j];
          const double d2 = dx * dx + dy * dy + dz * dz;
          const double rsum = p.radius[i] + p.radius[j];
          if (d2 >= rsum * rsum)
            continue;
          const Kinematics kin = pair_kinematics(p, i, j, dx, dy, dz, d2, rsum);
          // the stored history is the one after the last step: evaluate
          // with a zero-length increment so that it is reproduced, not moved
          typename Law::History h{{nl.spring_x[k], nl.spring_y[k],
                                   nl.spring_z[k]},
                                  {nl.roll_x[k], nl.roll_y[k], nl.roll_z[k]}};
          const PairForce f =
            Law::evaluate(table[p.type[i] * n_types + p.type[j]], kin, h,
                          0.0 * dt);
          visit(i, j, kin, f);
        }
  }

  /** @brief Observer: the force of every touching pair. */
  template <class Law>
  void collect_pair_forces(const std::vector<typename Law::Params> &table,
                           const unsigned int n_types, const ParticleArrays &p,
                           const NeighborList &nl, const double dt,
                           std::vector<ContactRecord> &out)
  {
    visit_touching_pairs<Law>(
      table, n_types, p, nl, dt,
      [](unsigned int, unsigned int) { return true; },
      [&](const unsigned int i, const unsigned int j, const Kinematics &kin,
          const PairForce &f) {
        ContactRecord r;
        r.id_i = p.id[i];
        r.id_j = p.id[j];
        r.fx = f.fx;
        r.fy = f.fy;
        r.fz = f.fz;
        r.cx = p.x[i] - kin.lever_i * kin.nx;
        r.cy = p.y[i] - kin.lever_i * kin.ny;
        r.cz = p.z[i] - kin.lever_i * kin.nz;
        r.xi = p.x[i];
        r.yi = p.y[i];
        r.zi = p.z[i];
        r.xj = p.x[j];
        r.yj = p.y[j];
        r.zj = p.z[j];
        r.tiz = f.tiz;
        r.tjz = f.tjz;
        out.push_back(r);
      });
  }
} // namespace torshear::dem

#endif
