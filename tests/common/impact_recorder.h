#ifndef TORSHEAR_TESTS_COMMON_IMPACT_RECORDER_H
#define TORSHEAR_TESTS_COMMON_IMPACT_RECORDER_H

#include "dem/dem_solver.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace torshear::test_support
{
  /** @brief Peak force, peak overlap and duration of one impact. */
  struct ImpactRecord
  {
    double max_force = 0.0;   ///< [N]
    double max_overlap = 0.0; ///< [m]
    double start = -1.0;      ///< first time in contact [s]
    double end = -1.0;        ///< first time out of contact after [s]
    double duration() const { return end - start; }
  };

  /**
   * @brief Runs a case of spheres hitting the plane z = 0 to its end time;
   * the overlap of particle i is r_i - z_i and the force is f_z.
   * Returns one record per global id.
   */
  inline std::vector<ImpactRecord> run_plane_impacts(dem::DemSolver &solver)
  {
    const auto &p = solver.particles();
    const unsigned int n = p.n_local;
    std::vector<ImpactRecord> records(n);
    const double end = solver.parameters().end_time;
    while (solver.time() < end * (1.0 - 1.0e-12))
      {
        solver.step();
        for (unsigned int id = 0; id < n; ++id)
          {
            const unsigned int i = solver.index_of(id);
            const double overlap = p.radius[i] - p.z[i];
            ImpactRecord &r = records[id];
            if (overlap > 0.0)
              {
                if (r.start < 0.0)
                  r.start = solver.time() - 0.5 * solver.time_step();
                r.max_overlap = std::max(r.max_overlap, overlap);
                r.max_force = std::max(r.max_force, std::abs(p.fz[i]));
              }
            else if (r.start >= 0.0 && r.end < 0.0)
              r.end = solver.time() - 0.5 * solver.time_step();
          }
      }
    return records;
  }

  /** @brief Hertz closed forms of an elastic normal impact. */
  struct HertzImpact
  {
    double max_overlap, max_force, duration;
  };
  /**
   * @param[in] m_star [kg], r_star [m], e_star [Pa], v relative speed [m/s]
   * delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5),
   * F_max = 4/3 E* sqrt(R*) delta_max^(3/2), t_c = 2.943 delta_max / v
   * (science notes 1.1; 2.943 = (4/5) sqrt(pi) Gamma(2/5) / Gamma(9/10)).
   */
  inline HertzImpact hertz_impact(const double m_star, const double r_star,
                                  const double e_star, const double v)
  {
    const double dmax =
      std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)),
               0.4);
    const double factor =
      0.8 * std::sqrt(M_PI) * std::tgamma(0.4) / std::tgamma(0.9);
    return {dmax,
            (4.0 / 3.0) * e_star * std::sqrt(r_star) * std::pow(dmax, 1.5),
            factor * dmax / v};
  }
} // namespace torshear::test_support

#endif
