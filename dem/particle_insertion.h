#ifndef TORSHEAR_DEM_PARTICLE_INSERTION_H
#define TORSHEAR_DEM_PARTICLE_INSERTION_H

#include "dem/dem_parameters.h"

namespace torshear::dem
{
  struct ParticleArrays;

  /**
   * @brief Random sequential insertion of non-overlapping spheres in a box
   * or vertical cylinder, radii uniform in [r_min, r_max]. Deterministic
   * for a given seed (own 64-bit generator, independent of the standard
   * library's distributions). Throws InputError if the region cannot hold
   * the requested number.
   */
  void insert_particles(const DemParameters::Insertion &spec,
                        unsigned int material, double density,
                        ParticleArrays &p);

  /** @brief Uniform double in [0, 1) from a splitmix64 state. */
  double uniform01(std::uint64_t &state);
} // namespace torshear::dem

#endif
