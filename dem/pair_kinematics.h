#ifndef TORSHEAR_DEM_PAIR_KINEMATICS_H
#define TORSHEAR_DEM_PAIR_KINEMATICS_H

#include "dem/contact_models/kinematics.h"
#include "dem/particle_arrays.h"

#include <cmath>
#include <cstdint>

namespace torshear::dem
{
  /**
   * @brief Kinematics of the touching pair (i, j), given their centre
   * offset (dx, dy, dz) = x_i - x_j, its squared length d2 and the radius
   * sum rsum, with d2 < rsum^2 (docs/theory/contact_hertz_mindlin.md,
   * section 2; eq. (7) for the relative velocity of the contact points).
   * The one routine of the force loop (dem/pair_forces.h) and of the
   * observers, so that an observed force is the applied one bit for bit.
   */
  inline Kinematics pair_kinematics(const ParticleArrays &p,
                                    const unsigned int i, const std::uint32_t j,
                                    const double dx, const double dy,
                                    const double dz, const double d2,
                                    const double rsum)
  {
    const double ri = p.radius[i];
    const double d = std::sqrt(d2);
    const double inv_d = 1.0 / d;
    Kinematics kin;
    kin.nx = dx * inv_d;
    kin.ny = dy * inv_d;
    kin.nz = dz * inv_d;
    kin.overlap = rsum - d;
    kin.r_star = ri * p.radius[j] / rsum;
    kin.m_star = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
    kin.lever_i = ri - 0.5 * kin.overlap;
    kin.lever_j = p.radius[j] - 0.5 * kin.overlap;
    // eq. (7): v_rel = v_i - v_j - (a_i w_i + a_j w_j) x n
    const double ax = kin.lever_i * p.wx[i] + kin.lever_j * p.wx[j];
    const double ay = kin.lever_i * p.wy[i] + kin.lever_j * p.wy[j];
    const double az = kin.lever_i * p.wz[i] + kin.lever_j * p.wz[j];
    const double rvx = p.vx[i] - p.vx[j] - (ay * kin.nz - az * kin.ny);
    const double rvy = p.vy[i] - p.vy[j] - (az * kin.nx - ax * kin.nz);
    const double rvz = p.vz[i] - p.vz[j] - (ax * kin.ny - ay * kin.nx);
    const double vn = rvx * kin.nx + rvy * kin.ny + rvz * kin.nz;
    kin.normal_velocity = vn;
    kin.vtx = rvx - vn * kin.nx;
    kin.vty = rvy - vn * kin.ny;
    kin.vtz = rvz - vn * kin.nz;
    kin.wrx = p.wx[i] - p.wx[j];
    kin.wry = p.wy[i] - p.wy[j];
    kin.wrz = p.wz[i] - p.wz[j];
    return kin;
  }
} // namespace torshear::dem

#endif
