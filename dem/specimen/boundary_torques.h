#ifndef TORSHEAR_DEM_SPECIMEN_BOUNDARY_TORQUES_H
#define TORSHEAR_DEM_SPECIMEN_BOUNDARY_TORQUES_H

#include "dem/dem_solver.h"

#include <array>
#include <cstdint>
#include <vector>

namespace torshear::dem
{
  /**
   * @brief Moments about the z axis of the contact forces, taken at the
   * contact points, on the members of each of two motion groups (1-based),
   * whatever their material (cap spheres, glued soil, sealed membrane),
   * from particles of material `type` outside the group, in one sweep of
   * DemSolver::visit_touching_pairs [N m]: the torque a rigid body passes
   * to the soil (minus it), or a glued band receives.
   */
  std::array<double, 2> band_torques_z(const DemSolver &solver,
                                       std::array<std::uint16_t, 2> groups,
                                       std::uint16_t type);

  /** @brief band_torques_z for one group [N m]. */
  double band_torque_z(const DemSolver &solver, std::uint16_t group,
                       std::uint16_t type);

  /**
   * @brief Cumulative torque through the plane z = z0: for each r_k, the
   * moment about the z axis of the contact forces on the upper particle
   * of the pairs of material `type` that straddle the plane, with the
   * contact point inside r_k of the axis [N m] (radii increasing).
   */
  std::vector<double> plane_torque_z(const DemSolver &solver, double z0,
                                     const std::vector<double> &radii,
                                     std::uint16_t type);
} // namespace torshear::dem

#endif
