#include "dem/force_accumulator.h"

#include <algorithm>

namespace torshear::dem
{
  void ForceAccumulator::prepare(ParticleArrays &p, const unsigned int n_parts)
  {
    const unsigned int n = p.size();
    scratch_.resize(n_parts > 1 ? n_parts - 1 : 0);
    slices_.resize(n_parts);
    slices_[0] = {p.fx.data(), p.fy.data(), p.fz.data(),
                  p.tx.data(), p.ty.data(), p.tz.data()};
    for (unsigned int t = 1; t < n_parts; ++t)
      {
        auto &s = scratch_[t - 1];
        s.assign(6 * static_cast<std::size_t>(n), 0.0);
        double *b = s.data();
        slices_[t] = {b, b + n, b + 2 * n, b + 3 * n, b + 4 * n, b + 5 * n};
      }
  }

  void ForceAccumulator::reduce(ParticleArrays &p) const
  {
    const unsigned int n = p.size();
    for (unsigned int t = 1; t < slices_.size(); ++t)
      {
        const ForceSlice &s = slices_[t];
        for (unsigned int i = 0; i < n; ++i)
          {
            p.fx[i] += s.fx[i];
            p.fy[i] += s.fy[i];
            p.fz[i] += s.fz[i];
            p.tx[i] += s.tx[i];
            p.ty[i] += s.ty[i];
            p.tz[i] += s.tz[i];
          }
      }
  }
} // namespace torshear::dem
