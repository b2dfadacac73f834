#ifndef TORSHEAR_DEM_WATCHDOG_H
#define TORSHEAR_DEM_WATCHDOG_H

#include "dem/contact_tally.h"
#include "dem/dem_parameters.h"
#include "dem/particle_arrays.h"

namespace torshear::dem
{
  /**
   * @brief Whether particle i's position, velocity and force are finite and
   * its centre inside the watchdog's box (the hot test of every step).
   */
  inline bool particle_sane(const ParticleArrays &p, const unsigned int i,
                            const DemParameters &w)
  {
    const bool finite =
      std::isfinite(p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i] +
                    p.fx[i] + p.fy[i] + p.fz[i]);
    return finite & (p.x[i] >= w.domain_min[0]) & (p.x[i] <= w.domain_max[0]) &
           (p.y[i] >= w.domain_min[1]) & (p.y[i] <= w.domain_max[1]) &
           (p.z[i] >= w.domain_min[2]) & (p.z[i] <= w.domain_max[2]);
  }

  /**
   * @brief After a step whose test failed, or whose worst overlap exceeds
   * 'dem/watchdog/overlap limit': PhysicsError naming the first faulty
   * particle (id, position, velocity) or pair, the time and step, and the
   * likely cause. Returns when nothing is wrong.
   */
  void report_watchdog(const ParticleArrays &p, const DemParameters &w,
                       const ContactTally &tally, double time,
                       unsigned long step);
} // namespace torshear::dem

#endif
