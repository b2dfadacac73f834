#include "dem/cell_grid.h"

#include "dem/particle_arrays.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace torshear::dem
{
  void CellGrid::bin(const ParticleArrays &p, const unsigned int n,
                     const double min_cell_size)
  {
    std::array<double, 3> lo{{std::numeric_limits<double>::max(),
                              std::numeric_limits<double>::max(),
                              std::numeric_limits<double>::max()}};
    std::array<double, 3> hi{{-lo[0], -lo[1], -lo[2]}};
    for (unsigned int i = 0; i < n; ++i)
      {
        lo[0] = std::min(lo[0], p.x[i]);
        lo[1] = std::min(lo[1], p.y[i]);
        lo[2] = std::min(lo[2], p.z[i]);
        hi[0] = std::max(hi[0], p.x[i]);
        hi[1] = std::max(hi[1], p.y[i]);
        hi[2] = std::max(hi[2], p.z[i]);
      }
    if (n == 0)
      lo = hi = {{0.0, 0.0, 0.0}};
    cell_size_ = min_cell_size;
    const double max_cells = 2.0 * n + 8.0;
    for (;;)
      {
        double total = 1.0;
        for (unsigned int d = 0; d < 3; ++d)
          {
            dims_[d] = 1 + static_cast<int>((hi[d] - lo[d]) / cell_size_);
            total *= dims_[d];
          }
        if (total <= max_cells)
          break;
        cell_size_ *= 1.25;
      }
    origin_ = lo;

    const unsigned int n_cells =
      static_cast<unsigned int>(dims_[0] * dims_[1] * dims_[2]);
    std::vector<unsigned int> cell(n);
    start_.assign(n_cells + 1, 0);
    for (unsigned int i = 0; i < n; ++i)
      {
        const double pos[3] = {p.x[i], p.y[i], p.z[i]};
        int c[3];
        for (unsigned int d = 0; d < 3; ++d)
          c[d] = std::min(dims_[d] - 1,
                          static_cast<int>((pos[d] - origin_[d]) / cell_size_));
        cell[i] = linear(c[0], c[1], c[2]);
        ++start_[cell[i] + 1];
      }
    for (unsigned int c = 0; c < n_cells; ++c)
      start_[c + 1] += start_[c];
    std::vector<unsigned int> fill(start_.begin(), start_.end() - 1);
    order_.resize(n);
    sorted_cell_.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      {
        const unsigned int k = fill[cell[i]]++;
        order_[k] = i;
        sorted_cell_[k] = cell[i];
      }
  }

  std::array<int, 3> CellGrid::cell_of_sorted(const unsigned int k) const
  {
    const int c = static_cast<int>(sorted_cell_[k]);
    return {
      {c % dims_[0], (c / dims_[0]) % dims_[1], c / (dims_[0] * dims_[1])}};
  }
} // namespace torshear::dem
