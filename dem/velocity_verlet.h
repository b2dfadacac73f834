#ifndef TORSHEAR_DEM_VELOCITY_VERLET_H
#define TORSHEAR_DEM_VELOCITY_VERLET_H

#include <cstdint>
#include <vector>

namespace torshear::dem
{
  struct ParticleArrays;

  /**
   * @brief Velocity Verlet for translation and rotation of free spheres
   * (groups whose entry in `prescribed` is 0; group 0 is always free),
   * docs/theory/time_integration.md, eqs. (1)-(4).
   */
  struct VelocityVerlet
  {
    /** @brief v += dt/2 F/m, w += dt/2 T/I, then x += dt v. */
    static void first_half(ParticleArrays &p, double dt, unsigned int n_threads,
                           const std::vector<std::uint8_t> &prescribed);
    /** @brief v += dt/2 F/m, w += dt/2 T/I. */
    static void second_half(ParticleArrays &p, double dt,
                            unsigned int n_threads,
                            const std::vector<std::uint8_t> &prescribed);
  };
} // namespace torshear::dem

#endif
