#ifndef TORSHEAR_DEM_WALLS_WALL_HISTORY_H
#define TORSHEAR_DEM_WALLS_WALL_HISTORY_H

#include <cstdint>
#include <vector>

namespace torshear::dem
{
  /**
   * @brief Contact history of every particle with one wall (one contact per
   * particle and wall), reordered with the particles.
   */
  struct WallHistory
  {
    std::vector<double> spring_x, spring_y, spring_z; ///< xi [m]
    std::vector<double> roll_x, roll_y, roll_z;       ///< rolling torque [N m]
    std::vector<std::uint8_t> touching;               ///< 1 while in contact

    void resize(const unsigned int n)
    {
      for (auto *v :
           {&spring_x, &spring_y, &spring_z, &roll_x, &roll_y, &roll_z})
        v->resize(n, 0.0);
      touching.resize(n, 0);
    }

    void reorder(const std::vector<unsigned int> &order)
    {
      std::vector<double> scratch(order.size());
      for (auto *v :
           {&spring_x, &spring_y, &spring_z, &roll_x, &roll_y, &roll_z})
        {
          for (std::size_t k = 0; k < order.size(); ++k)
            scratch[k] = (*v)[order[k]];
          v->swap(scratch);
          scratch.resize(order.size());
        }
      std::vector<std::uint8_t> flags(order.size());
      for (std::size_t k = 0; k < order.size(); ++k)
        flags[k] = touching[order[k]];
      touching.swap(flags);
    }
  };
} // namespace torshear::dem

#endif
