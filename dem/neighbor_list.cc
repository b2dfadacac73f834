#include "dem/neighbor_list.h"

#include "dem/cell_grid.h"
#include "dem/particle_arrays.h"

#include <algorithm>
#include <array>

namespace torshear::dem
{
  namespace
  {
    struct CarriedContact
    {
      std::uint32_t i, j;
      std::array<double, 6> history;
    };

    /** Old contacts with a non-zero history, in the new numbering, i < j,
     *  sorted by (i, j). Swapping i and j reverses the sign of both history
     *  vectors. */
    std::vector<CarriedContact>
    carried_contacts(const NeighborList &list,
                     const std::vector<unsigned int> &new_index_of_old)
    {
      const auto &first = list.first;
      std::vector<CarriedContact> carried;
      const unsigned int n_old =
        first.empty() ? 0u : static_cast<unsigned int>(first.size() - 1);
      for (unsigned int i = 0; i < n_old; ++i)
        for (std::uint32_t k = first[i]; k < first[i + 1]; ++k)
          {
            const std::array<double, 6> h{{list.spring_x[k], list.spring_y[k],
                                           list.spring_z[k], list.roll_x[k],
                                           list.roll_y[k], list.roll_z[k]}};
            if (h[0] == 0.0 && h[1] == 0.0 && h[2] == 0.0 && h[3] == 0.0 &&
                h[4] == 0.0 && h[5] == 0.0)
              continue;
            std::uint32_t a = new_index_of_old[i];
            std::uint32_t b = new_index_of_old[list.partner[k]];
            CarriedContact c{a, b, h};
            if (a > b)
              {
                c.i = b;
                c.j = a;
                for (double &v : c.history)
                  v = -v;
              }
            carried.push_back(c);
          }
      std::sort(carried.begin(), carried.end(),
                [](const CarriedContact &l, const CarriedContact &r) {
                  return l.i != r.i ? l.i < r.i : l.j < r.j;
                });
      return carried;
    }

    /** Appends to @p partner the j > i of @p cell within the cut-off. */
    void append_cell_partners(const ParticleArrays &p, const CellGrid &grid,
                              const double skin, const unsigned int i,
                              const unsigned int cell,
                              std::vector<std::uint32_t> &partner)
    {
      const unsigned int begin = std::max(grid.cell_begin(cell), i + 1);
      for (unsigned int j = begin; j < grid.cell_end(cell); ++j)
        {
          const double ddx = p.x[i] - p.x[j];
          const double ddy = p.y[i] - p.y[j];
          const double ddz = p.z[i] - p.z[j];
          const double cut = p.radius[i] + p.radius[j] + skin;
          if (ddx * ddx + ddy * ddy + ddz * ddz < cut * cut)
            partner.push_back(j);
        }
    }

    /** The CSR list from the cell stencil; rows come out with increasing
     *  partners because cells are visited in increasing linear order and
     *  the particles are sorted by cell. */
    void build_pairs(const ParticleArrays &p, const CellGrid &grid,
                     NeighborList &list)
    {
      const unsigned int n = p.size();
      list.first.assign(n + 1, 0);
      list.partner.clear();
      const auto &dims = grid.dims();
      for (unsigned int i = 0; i < n; ++i)
        {
          list.first[i] = static_cast<std::uint32_t>(list.partner.size());
          const std::array<int, 3> c = grid.cell_of_sorted(i);
          for (int dz = -1; dz <= 1; ++dz)
            {
              const int cz = c[2] + dz;
              if (cz < 0 || cz >= dims[2])
                continue;
              for (int dy = -1; dy <= 1; ++dy)
                {
                  const int cy = c[1] + dy;
                  if (cy < 0 || cy >= dims[1])
                    continue;
                  for (int dx = -1; dx <= 1; ++dx)
                    {
                      const int cx = c[0] + dx;
                      if (cx >= 0 && cx < dims[0])
                        append_cell_partners(p, grid, list.skin, i,
                                             grid.linear(cx, cy, cz),
                                             list.partner);
                    }
                }
            }
        }
      list.first[n] = static_cast<std::uint32_t>(list.partner.size());
    }

    /** Carries the history over by (i, j) lookup (merge of sorted lists). */
    void restore_histories(const std::vector<CarriedContact> &carried,
                           NeighborList &list)
    {
      const auto &first = list.first;
      const auto &partner = list.partner;
      const unsigned int n = static_cast<unsigned int>(first.size() - 1);
      const std::size_t m = partner.size();
      for (auto *v : {&list.spring_x, &list.spring_y, &list.spring_z,
                      &list.roll_x, &list.roll_y, &list.roll_z})
        v->assign(m, 0.0);
      list.touching.assign(m, 0);
      std::size_t c = 0;
      for (unsigned int i = 0; i < n && c < carried.size(); ++i)
        for (std::uint32_t k = first[i]; k < first[i + 1] && c < carried.size();
             ++k)
          {
            while (c < carried.size() &&
                   (carried[c].i < i ||
                    (carried[c].i == i && carried[c].j < partner[k])))
              ++c; // lost contact: separated beyond the skin
            if (c < carried.size() && carried[c].i == i &&
                carried[c].j == partner[k])
              {
                const auto &h = carried[c].history;
                list.spring_x[k] = h[0];
                list.spring_y[k] = h[1];
                list.spring_z[k] = h[2];
                list.roll_x[k] = h[3];
                list.roll_y[k] = h[4];
                list.roll_z[k] = h[5];
                list.touching[k] = 1;
                ++c;
              }
          }
    }
  } // namespace

  void NeighborList::rebuild(const ParticleArrays &p, const CellGrid &grid,
                             const std::vector<unsigned int> &new_index_of_old)
  {
    const auto carried = carried_contacts(*this, new_index_of_old);
    build_pairs(p, grid, *this);
    restore_histories(carried, *this);
    x0.assign(p.x.begin(), p.x.end());
    y0.assign(p.y.begin(), p.y.end());
    z0.assign(p.z.begin(), p.z.end());
    ++n_builds;
  }

  bool NeighborList::needs_rebuild(const ParticleArrays &p) const
  {
    if (x0.size() != p.size())
      return true;
    const double limit = 0.25 * skin * skin;
    for (unsigned int i = 0; i < p.size(); ++i)
      {
        const double dx = p.x[i] - x0[i];
        const double dy = p.y[i] - y0[i];
        const double dz = p.z[i] - z0[i];
        if (dx * dx + dy * dy + dz * dz > limit)
          return true;
      }
    return false;
  }
} // namespace torshear::dem
