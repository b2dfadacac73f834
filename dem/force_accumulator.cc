#include "dem/force_accumulator.h"

#include <algorithm>

namespace torshear::dem
{
  void ForceAccumulator::prepare(ParticleArrays &p,
                                 const unsigned int n_threads)
  {
    const unsigned int n = p.size();
    scratch_.resize(n_threads > 1 ? n_threads - 1 : 0);
    slices_.resize(n_threads);
    slices_[0] = {p.fx.data(), p.fy.data(), p.fz.data(),
                  p.tx.data(), p.ty.data(), p.tz.data()};
    const std::size_t size = 6 * static_cast<std::size_t>(n);
    for (unsigned int t = 1; t < n_threads; ++t)
      {
        auto &s = scratch_[t - 1];
        s.resize(size);
        double *b = s.data();
        slices_[t] = {b, b + n, b + 2 * n, b + 3 * n, b + 4 * n, b + 5 * n};
      }
    // zeroed by all threads (a serial memset per step left the others idle)
#pragma omp parallel for num_threads(n_threads) schedule(static)
    for (std::size_t k = 0; k < size; ++k)
      for (unsigned int t = 1; t < n_threads; ++t)
        scratch_[t - 1][k] = 0.0;
  }

  void ForceAccumulator::reduce(ParticleArrays &p) const
  {
    const unsigned int n = p.size();
    const unsigned int n_slices = static_cast<unsigned int>(slices_.size());
    // per particle in thread order: the same sums whatever splits i
#pragma omp parallel for num_threads(n_slices) schedule(static)
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int t = 1; t < n_slices; ++t)
        {
          const ForceSlice &s = slices_[t];
          p.fx[i] += s.fx[i];
          p.fy[i] += s.fy[i];
          p.fz[i] += s.fz[i];
          p.tx[i] += s.tx[i];
          p.ty[i] += s.ty[i];
          p.tz[i] += s.tz[i];
        }
  }
} // namespace torshear::dem
