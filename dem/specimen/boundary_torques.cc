#include "dem/specimen/boundary_torques.h"

#include <cmath>

namespace torshear::dem
{
  std::array<double, 2>
  band_torques_z(const DemSolver &solver,
                 const std::array<std::uint16_t, 2> groups,
                 const std::uint16_t type)
  {
    std::array<double, 2> t{{0.0, 0.0}};
    const ParticleArrays &p = solver.particles();
    solver.visit_touching_pairs(
      [&](const unsigned int i, const unsigned int j) {
        // a member of either group and a soil particle outside it
        if (p.group[i] == p.group[j])
          return false;
        const bool mi = p.group[i] == groups[0] || p.group[i] == groups[1];
        const bool mj = p.group[j] == groups[0] || p.group[j] == groups[1];
        return (mi && p.type[j] == type) || (mj && p.type[i] == type);
      },
      [&](const unsigned int i, const unsigned int j, const Kinematics &kin,
          const PairForce &f) {
        const double cx = p.x[i] - kin.lever_i * kin.nx;
        const double cy = p.y[i] - kin.lever_i * kin.ny;
        const double moment = cx * f.fy - cy * f.fx; // of the force on i
        for (unsigned int g = 0; g < 2; ++g)
          {
            if (p.group[i] == groups[g] && p.type[j] == type)
              t[g] += moment;
            else if (p.group[j] == groups[g] && p.type[i] == type)
              t[g] -= moment;
          }
      });
    return t;
  }

  double band_torque_z(const DemSolver &solver, const std::uint16_t group,
                       const std::uint16_t type)
  {
    return band_torques_z(solver, {{group, group}}, type)[0];
  }

  std::vector<double> plane_torque_z(const DemSolver &solver, const double z0,
                                     const std::vector<double> &radii,
                                     const std::uint16_t type)
  {
    std::vector<double> t(radii.size(), 0.0);
    const ParticleArrays &p = solver.particles();
    solver.visit_touching_pairs(
      [&](const unsigned int i, const unsigned int j) {
        return p.type[i] == type && p.type[j] == type &&
               (p.z[i] >= z0) != (p.z[j] >= z0);
      },
      [&](const unsigned int i, const unsigned int, const Kinematics &kin,
          const PairForce &f) {
        const double cx = p.x[i] - kin.lever_i * kin.nx;
        const double cy = p.y[i] - kin.lever_i * kin.ny;
        const double sign = p.z[i] >= z0 ? 1.0 : -1.0; // on the upper one
        const double moment = sign * (cx * f.fy - cy * f.fx);
        const double rc = std::hypot(cx, cy);
        for (std::size_t m = 0; m < radii.size(); ++m)
          if (rc < radii[m])
            t[m] += moment;
      });
    return t;
  }
} // namespace torshear::dem
