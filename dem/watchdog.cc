#include "dem/watchdog.h"

#include "common/errors.h"

#include <cmath>
#include <sstream>

namespace torshear::dem
{
  namespace
  {
    std::string where(const ParticleArrays &p, const unsigned int i)
    {
      std::ostringstream s;
      s.precision(6);
      s << "particle " << p.id[i] << " at (" << p.x[i] << ", " << p.y[i] << ", "
        << p.z[i] << ") m, velocity (" << p.vx[i] << ", " << p.vy[i] << ", "
        << p.vz[i] << ") m/s";
      return s.str();
    }

    std::string when(const double time, const unsigned long step)
    {
      std::ostringstream s;
      s.precision(9);
      s << "at t = " << time << " s (step " << step << ")";
      return s.str();
    }
  } // namespace

  void report_watchdog(const ParticleArrays &p, const DemParameters &w,
                       const ContactTally &tally, const double time,
                       const unsigned long step)
  {
    for (unsigned int i = 0; i < p.n_local; ++i)
      {
        if (particle_sane(p, i, w))
          continue;
        const bool finite =
          std::isfinite(p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i] +
                        p.fx[i] + p.fy[i] + p.fz[i]);
        if (!finite)
          throw PhysicsError(
            "watchdog: non-finite position, velocity or force of " +
            where(p, i) + " " + when(time, step) +
            ". Likely cause: a time step too large for the stiffest "
            "contact ('dem/simulation/time step fraction'), or a wall or "
            "motion group pushing the particle into another.");
        std::ostringstream box;
        box << "[" << w.domain_min[0] << ", " << w.domain_max[0] << "] x ["
            << w.domain_min[1] << ", " << w.domain_max[1] << "] x ["
            << w.domain_min[2] << ", " << w.domain_max[2] << "] m";
        throw PhysicsError("watchdog: " + where(p, i) + " left the domain " +
                           box.str() + " ('dem/watchdog/domain min/max') " +
                           when(time, step) +
                           ". Likely cause: a missing or leaking wall (a "
                           "particle through the membrane or a plane), or an "
                           "explosion of overlaps.");
      }
    if (tally.worst_overlap_ratio > w.overlap_limit)
      {
        // a wall contact has worst_j == worst_i (dem/wall_forces.h)
        const std::string partner = tally.worst_j == tally.worst_i ?
                                      std::string("a wall") :
                                      where(p, tally.worst_j);
        std::ostringstream m;
        m.precision(4);
        m << "watchdog: overlap " << tally.worst_overlap_ratio
          << " x the smaller radius (limit " << w.overlap_limit
          << ", 'dem/watchdog/overlap limit') between "
          << where(p, tally.worst_i) << " and " << partner << " "
          << when(time, step)
          << ". Likely cause: a time step too large for the impact speeds, a "
             "contact stiffness too small for the load, or particles "
             "inserted overlapping.";
        throw PhysicsError(m.str());
      }
  }
} // namespace torshear::dem
