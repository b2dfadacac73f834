#ifndef TORSHEAR_DEM_FORCE_ACCUMULATOR_H
#define TORSHEAR_DEM_FORCE_ACCUMULATOR_H

#include "dem/particle_arrays.h"

#include <vector>

namespace torshear::dem
{
  /** @brief One thread's force/torque accumulators (SoA). */
  struct ForceSlice
  {
    double *fx, *fy, *fz, *tx, *ty, *tz;
  };

  /**
   * @brief Per-thread force buffers: thread 0 writes into the particle
   * arrays, thread t > 0 into its own scratch, reduced in thread order, so
   * results are bitwise reproducible for a given thread count.
   */
  class ForceAccumulator
  {
  public:
    /** @brief Sizes and zeroes the scratch of threads 1..n_threads-1. */
    void prepare(ParticleArrays &p, unsigned int n_threads);

    ForceSlice slice(unsigned int thread) const { return slices_[thread]; }

    /** @brief Adds every scratch buffer into the particle arrays. */
    void reduce(ParticleArrays &p) const;

    unsigned int n_threads() const
    {
      return static_cast<unsigned int>(slices_.size());
    }

  private:
    std::vector<std::vector<double>> scratch_;
    std::vector<ForceSlice> slices_;
  };
} // namespace torshear::dem

#endif
