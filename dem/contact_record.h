#ifndef TORSHEAR_DEM_CONTACT_RECORD_H
#define TORSHEAR_DEM_CONTACT_RECORD_H

#include <cstdint>
#include <vector>

namespace torshear::dem
{
  /** @brief One touching pair at the current state (an observer's view). */
  struct ContactRecord
  {
    std::uint64_t id_i, id_j; ///< global ids
    double fx, fy, fz;        ///< force on i [N] (on j: minus)
    double cx, cy, cz;        ///< contact point [m]
    double xi, yi, zi;        ///< centre of i [m]
    double xj, yj, zj;        ///< centre of j [m]
    double tiz, tjz;          ///< axial (z) contact torques on i and j [N m]
  };
} // namespace torshear::dem

#endif
