#ifndef TORSHEAR_DEM_NEIGHBOR_LIST_H
#define TORSHEAR_DEM_NEIGHBOR_LIST_H

#include <cstdint>
#include <vector>

namespace torshear::dem
{
  struct ParticleArrays;
  class CellGrid;

  /**
   * @brief Verlet half list in CSR form (pairs i < j within
   * r_i + r_j + skin) with the contact history arrays parallel to
   * partner. History is carried over by (i, j) lookup only at rebuilds.
   */
  struct NeighborList
  {
    std::vector<std::uint32_t> first;   ///< n + 1 offsets
    std::vector<std::uint32_t> partner; ///< j of entries [first[i], first[i+1])
    std::vector<double> spring_x, spring_y, spring_z; ///< tangential xi [m]
    std::vector<double> roll_x, roll_y, roll_z;       ///< rolling torque [N m]
    /// 1 while the pair touches; a pair that stops touching has its history
    /// zeroed once, so untouched pairs cost one byte read per step
    std::vector<std::uint8_t> touching;

    double skin = 0.0;              ///< [m]
    std::vector<double> x0, y0, z0; ///< positions at the last build [m]
    unsigned int n_builds = 0;

    /**
     * @brief Rebuilds the list for particles already sorted by the grid.
     * @param[in] new_index_of_old maps the particle indices of the previous
     *   build to the current ones (identity if nothing moved in memory)
     */
    void rebuild(const ParticleArrays &p, const CellGrid &grid,
                 const std::vector<unsigned int> &new_index_of_old);

    /** @brief True when a particle moved more than skin/2 since the build. */
    bool needs_rebuild(const ParticleArrays &p) const;

    std::size_t n_pairs() const { return partner.size(); }
  };
} // namespace torshear::dem

#endif
