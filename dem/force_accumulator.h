#ifndef TORSHEAR_DEM_FORCE_ACCUMULATOR_H
#define TORSHEAR_DEM_FORCE_ACCUMULATOR_H

#include "dem/particle_arrays.h"

#include <vector>

namespace torshear::dem
{
  /** @brief One partition's force/torque accumulators (SoA). */
  struct ForceSlice
  {
    double *fx, *fy, *fz, *tx, *ty, *tz;
  };

  /**
   * @brief Force buffers of a fixed number of partitions of the particle
   * loop: partition 0 writes into the particle arrays, partition k > 0 into
   * its own scratch, reduced in partition order. The sums depend on the
   * number of partitions only, not on the threads that run them, so a run
   * is bitwise the same with 1 thread or many ('dem/simulation/force
   * partitions', docs/theory/time_integration.md).
   */
  class ForceAccumulator
  {
  public:
    /** @brief Sizes and zeroes the scratch of partitions 1..n_parts-1. */
    void prepare(ParticleArrays &p, unsigned int n_parts);

    ForceSlice slice(unsigned int part) const { return slices_[part]; }

    /** @brief Adds every scratch buffer into the particle arrays. */
    void reduce(ParticleArrays &p) const;

    unsigned int n_partitions() const
    {
      return static_cast<unsigned int>(slices_.size());
    }

  private:
    std::vector<std::vector<double>> scratch_;
    std::vector<ForceSlice> slices_;
  };
} // namespace torshear::dem

#endif
