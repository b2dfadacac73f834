#ifndef TORSHEAR_DEM_CELL_GRID_H
#define TORSHEAR_DEM_CELL_GRID_H

#include <array>
#include <vector>

namespace torshear::dem
{
  struct ParticleArrays;

  /**
   * @brief Linked cells over the bounding box of the particles; particles
   * are sorted by cell (z-major lexicographic order) so that the contents
   * of every cell are contiguous.
   */
  class CellGrid
  {
  public:
    /**
     * @brief Bins the first n particles into cells of edge at least
     * min_cell_size [m]; fills order(): new index k -> old index.
     * The number of cells is capped near 2 n by enlarging the cells.
     */
    void bin(const ParticleArrays &p, unsigned int n, double min_cell_size);

    /** @brief After bin(): sort permutation, new index -> old index. */
    const std::vector<unsigned int> &order() const { return order_; }

    /** @brief After the particles were reordered: [begin, end) of cell c. */
    unsigned int cell_begin(const unsigned int c) const { return start_[c]; }
    unsigned int cell_end(const unsigned int c) const { return start_[c + 1]; }

    /** @brief Cell of a particle from its old (pre-sort) index. */
    std::array<int, 3> cell_of_sorted(unsigned int k) const;

    const std::array<int, 3> &dims() const { return dims_; }
    unsigned int linear(const int ix, const int iy, const int iz) const
    {
      return static_cast<unsigned int>((iz * dims_[1] + iy) * dims_[0] + ix);
    }

  private:
    std::array<double, 3> origin_{};
    double cell_size_ = 0.0;
    std::array<int, 3> dims_{{1, 1, 1}};
    std::vector<unsigned int> order_;
    std::vector<unsigned int> start_;
    std::vector<unsigned int> sorted_cell_; ///< cell of new index k
  };
} // namespace torshear::dem

#endif
