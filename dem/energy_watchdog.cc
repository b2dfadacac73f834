#include "dem/energy_watchdog.h"

#include "common/errors.h"

#include <sstream>

namespace torshear::dem
{
  namespace
  {
    /** Index of the particle of largest kinetic energy. */
    unsigned int most_energetic(const ParticleArrays &p)
    {
      unsigned int best = 0;
      double best_e = -1.0;
      for (unsigned int i = 0; i < p.n_local; ++i)
        {
          const double e = p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] +
                                        p.vz[i] * p.vz[i]);
          if (e > best_e)
            {
              best_e = e;
              best = i;
            }
        }
      return best;
    }

    [[noreturn]] void trip(const EnergyReading &then, const EnergyReading &now,
                           const double factor, const ParticleArrays &p,
                           const double time, const unsigned long step)
    {
      std::ostringstream m;
      m.precision(4);
      m << "watchdog: kinetic energy grew from " << then.kinetic << " J to "
        << now.kinetic << " J (more than " << factor
        << " x, 'dem/watchdog/kinetic energy factor') within one window "
           "('dem/watchdog/kinetic energy window') while nothing drove the "
           "particles, and the total energy grew by "
        << now.total - then.total << " J";
      if (p.n_local > 0)
        {
          const unsigned int i = most_energetic(p);
          m.precision(6);
          m << "; fastest: particle " << p.id[i] << " at (" << p.x[i] << ", "
            << p.y[i] << ", " << p.z[i] << ") m, velocity (" << p.vx[i] << ", "
            << p.vy[i] << ", " << p.vz[i] << ") m/s";
        }
      m.precision(9);
      m << ", at t = " << time << " s (step " << step
        << "). Likely cause: a time step too large for the stiffest contact "
           "('dem/simulation/time step fraction'), or a contact stiffness or "
           "damping outside the law's stable range.";
      throw PhysicsError(m.str());
    }
  } // namespace

  void EnergyWatchdog::observe(const EnergyReading &now, const bool driven,
                               const ParticleArrays &p, const double time,
                               const unsigned long step)
  {
    next_ = time + window_;
    if (have_reading_ && !driven)
      {
        const double gain = now.kinetic - last_.kinetic;
        const double created = now.total - last_.total;
        const double floor = 1e-3 * (last_.stored + last_.kinetic);
        if (now.kinetic > factor_ * last_.kinetic && created > 0.5 * gain &&
            created > floor)
          trip(last_, now, factor_, p, time, step);
      }
    last_ = now;
    have_reading_ = !driven;
  }
} // namespace torshear::dem
