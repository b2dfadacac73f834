#ifndef TORSHEAR_DEM_WALLS_WALL_CYLINDER_H
#define TORSHEAR_DEM_WALLS_WALL_CYLINDER_H

#include <cmath>

namespace torshear::dem
{
  /**
   * @brief Finite rigid cylinder with a vertical axis; particles touch its
   * inner surface between z_min and z_max. It may spin about its axis.
   */
  struct WallCylinder
  {
    double cx = 0.0, cy = 0.0;        ///< axis position [m]
    double radius = 0.025;            ///< [m]
    double z_min = 0.0, z_max = 0.15; ///< extent [m]
    double angular_velocity = 0.0;    ///< about +z [rad/s]
    unsigned int material = 0;

    /**
     * @brief Distance from the point to the inner surface (positive
     * inside); outputs the unit normal from wall to particle (inwards).
     * Points outside [z_min, z_max] or on the axis get a huge distance.
     */
    double distance(const double x, const double y, const double z, double &ux,
                    double &uy, double &uz) const noexcept
    {
      const double dx = x - cx;
      const double dy = y - cy;
      const double rho = std::sqrt(dx * dx + dy * dy);
      if (z < z_min || z > z_max || rho == 0.0)
        {
          ux = uy = uz = 0.0;
          return 1.0e300;
        }
      ux = -dx / rho;
      uy = -dy / rho;
      uz = 0.0;
      return radius - rho;
    }

    /** @brief Cheap test without sqrt; false only if surely not touching. */
    bool may_touch(const double x, const double y, const double z,
                   const double r) const noexcept
    {
      const double dx = x - cx, dy = y - cy;
      const double inner = radius - r;
      return z >= z_min && z <= z_max &&
             (inner <= 0.0 || dx * dx + dy * dy > inner * inner);
    }

    void move(const double) noexcept {}

    void velocity_at(const double x, const double y, const double, double &ux,
                     double &uy, double &uz) const noexcept
    {
      ux = -angular_velocity * (y - cy);
      uy = angular_velocity * (x - cx);
      uz = 0.0;
    }
  };
} // namespace torshear::dem

#endif
