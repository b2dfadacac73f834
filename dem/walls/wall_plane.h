#ifndef TORSHEAR_DEM_WALLS_WALL_PLANE_H
#define TORSHEAR_DEM_WALLS_WALL_PLANE_H

#include <cmath>

namespace torshear::dem
{
  /**
   * @brief Infinite rigid plane through a point with a unit normal pointing
   * into the particle side; it may translate with a constant velocity.
   */
  struct WallPlane
  {
    double px = 0.0, py = 0.0, pz = 0.0; ///< point on the plane [m]
    double nx = 0.0, ny = 0.0, nz = 1.0; ///< unit normal [-]
    double vx = 0.0, vy = 0.0, vz = 0.0; ///< velocity [m/s]
    unsigned int material = 0;

    /**
     * @brief Signed distance of a point to the plane; contact when it is
     * below the radius. Outputs the unit normal from wall to particle.
     */
    double distance(const double x, const double y, const double z, double &ux,
                    double &uy, double &uz) const noexcept
    {
      ux = nx;
      uy = ny;
      uz = nz;
      return (x - px) * nx + (y - py) * ny + (z - pz) * nz;
    }

    /** @brief Cheap test; false only if the sphere surely does not touch. */
    bool may_touch(const double, const double, const double,
                   const double) const noexcept
    {
      return true;
    }

    /** @brief Advances the plane by its velocity over dt [s]. */
    void move(const double dt) noexcept
    {
      px += vx * dt;
      py += vy * dt;
      pz += vz * dt;
    }

    void velocity_at(const double, const double, const double, double &ux,
                     double &uy, double &uz) const noexcept
    {
      ux = vx;
      uy = vy;
      uz = vz;
    }
  };
} // namespace torshear::dem

#endif
