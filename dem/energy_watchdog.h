#ifndef TORSHEAR_DEM_ENERGY_WATCHDOG_H
#define TORSHEAR_DEM_ENERGY_WATCHDOG_H

#include "dem/particle_arrays.h"

namespace torshear::dem
{
  /**
   * @brief Energy balance of one instant, as the watchdog compares it [J]:
   * the kinetic energy and the total (kinetic + elastic + gravitational +
   * dissipated + stored in coupled bodies), which an undriven run conserves.
   */
  struct EnergyReading
  {
    double kinetic = 0.0;
    double stored = 0.0; ///< elastic + stored in coupled bodies
    double total = 0.0;
  };

  /**
   * @brief The watchdog on energy created from nothing
   * (docs/theory/checkpoint.md, "Watchdogs"). Once per `window` of simulated
   * time it compares the energy with the previous reading. While nothing
   * drives the particles (no moving wall, no driven motion group or coupled
   * body), a kinetic energy that grew by more than `factor` while the total
   * energy grew by more than half that gain (and by more than 1e-3 of the
   * energy stored at the window's start) cannot come from gravity or
   * released contacts: it is an instability. A driven window only restarts
   * the comparison. Reads the state only; changes no number.
   */
  class EnergyWatchdog
  {
  public:
    /** factor 0: off. */
    EnergyWatchdog(double factor, double window)
      : factor_(factor)
      , window_(window)
    {}

    /** @brief True when a reading is due at this time [s]. */
    bool due(const double time) const { return factor_ > 0.0 && time >= next_; }

    /**
     * @brief Takes the reading of this time; PhysicsError naming the
     * particle of largest kinetic energy, the time and step, both energies
     * and the likely cause when it trips.
     */
    void observe(const EnergyReading &now, bool driven, const ParticleArrays &p,
                 double time, unsigned long step);

  private:
    double factor_;
    double window_;
    double next_ = 0.0;
    bool have_reading_ = false;
    EnergyReading last_;
  };
} // namespace torshear::dem

#endif
