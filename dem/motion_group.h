#ifndef TORSHEAR_DEM_MOTION_GROUP_H
#define TORSHEAR_DEM_MOTION_GROUP_H

#include <cstdint>
#include <vector>

namespace torshear::dem
{
  struct ParticleArrays;

  /**
   * @brief Particles whose motion is prescribed instead of integrated:
   * fixed, constant velocity, or a rotation about a vertical axis by the
   * angle theta(t) = theta_0 sin(2 pi f t) + omega_0 t
   * (docs/theory/time_integration.md, eq. 5).
   */
  struct MotionGroup
  {
    enum class Kind
    {
      fixed,
      velocity,
      rotation
    };
    Kind kind = Kind::fixed;
    double vx = 0.0, vy = 0.0, vz = 0.0;   ///< velocity [m/s]
    double axis_x = 0.0, axis_y = 0.0;     ///< rotation axis position [m]
    double amplitude = 0.0;                ///< theta_0 [rad]
    double frequency = 0.0;                ///< f [Hz]
    double angular_rate = 0.0;             ///< omega_0 [rad/s]

    /// reference positions of the members at t = 0, by global id [m]
    std::vector<std::uint64_t> member_ids;
    std::vector<double> x_ref, y_ref, z_ref;

    /** @brief Angle theta(t) [rad]. */
    double angle(double time) const;
    /** @brief Rate d theta / dt [rad/s]. */
    double angle_rate(double time) const;

    /**
     * @brief Records the members (particles with group == group_index) and
     * their reference positions.
     */
    void capture(const ParticleArrays &p, std::uint16_t group_index);

    /**
     * @brief Sets position, velocity and angular velocity of the members at
     * time t (+ dt for velocity motion: x += v dt).
     * @param[in] index_of_id current local index of every global id
     */
    void impose(ParticleArrays &p, const std::vector<unsigned int> &index_of_id,
                double time, double dt) const;
  };
} // namespace torshear::dem

#endif
