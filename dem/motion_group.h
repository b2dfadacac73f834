#ifndef TORSHEAR_DEM_MOTION_GROUP_H
#define TORSHEAR_DEM_MOTION_GROUP_H

#include <array>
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
  public:
    enum class Kind
    {
      fixed,
      velocity,
      rotation,
      rigid_body, ///< one body: vertical translation, rotation about the axis
      tethered    ///< integrated; spring to x_ref plus a constant force
    };
    Kind kind = Kind::fixed;
    double vx = 0.0, vy = 0.0, vz = 0.0; ///< velocity [m/s]
    double axis_x = 0.0, axis_y = 0.0;   ///< rotation axis position [m]
    double amplitude = 0.0;              ///< theta_0 [rad]
    double frequency = 0.0;              ///< f [Hz]
    double angular_rate = 0.0;           ///< omega_0 [rad/s]
    /// if not empty, theta(t) is a sequence of sinusoids instead: segment k
    /// {t_k, theta_k, f_k} gives theta_k sin(2 pi f_k (t - t_k)) from t_k to
    /// t_{k+1} (0 before the first), t_k increasing [s, rad, Hz]
    std::vector<std::array<double, 3>> schedule;

    // rigid_body: body state and loads (eqs. 6-8 of the theory page)
    bool translation_free = true; ///< vertical translation free
    bool rotation_free = false;   ///< else theta(t) as 'rotation'
    double applied_force = 0.0;   ///< axial load F_z on the body [N]
    double force_ramp_time = 0.0; ///< F_z rises linearly over it [s]
    double applied_torque = 0.0;  ///< T_z about the axis [N m]
    /// > 0 (with rotation_free = false): theta(t) is the angle of the drive,
    /// which turns the body through a torsional spring of this stiffness
    /// (an elastic cap between the drive and its glued band, eq. 8a of
    /// docs/theory/time_integration.md); 0: the body turns by theta(t)
    /// itself [N m/rad]
    double drive_stiffness = 0.0;
    double body_mass = 0.0;                   ///< 0: sum of member masses [kg]
    double body_inertia = 0.0;                ///< 0: sum m r^2 + I_p [kg m^2]
    double z_offset = 0.0, z_velocity = 0.0;  ///< [m], [m/s]
    double body_angle = 0.0, body_rate = 0.0; ///< [rad], [rad/s]
    double body_force = 0.0, body_torque = 0.0; ///< last resultant [N], [N m]

    // tethered: F = -k (x - x_ref) - c v - f_radial (x_ref,h - axis)/|...|
    double tether_stiffness = 100.0; ///< k [N/m]
    double tether_damping = 0.0;     ///< c [N s/m]
    double radial_force = 0.0;       ///< inward (> 0) force [N]
    /// > 0: the reference of every member is its initial position moved
    /// radially to this distance from the axis (the study's membrane is
    /// tethered to the cylinder it was generated on) [m]
    double tether_reference_radius = 0.0;
    /// false: the spring acts only tangentially and vertically (the
    /// pressure alone acts radially: the membrane holds its place on the
    /// surface but does not pull out of the pores)
    bool tether_radial = true;
    /// false: the drag acts only radially and vertically (it damps the
    /// tether oscillation), not along e_theta, where it would be a viscous
    /// anchor of a twisting specimen to the ground
    bool tether_tangential_drag = true;
    /// > 0: servo on the radial force (the same for every member) holding
    /// the members' total outward contact force at this value [N]
    double target_contact_force = 0.0;
    double servo_time = 2.0e-3;      ///< relaxation time of the servo [s]
    double servo_scale = 1.0;        ///< radial force / radial_force [-]
    double last_contact_force = 0.0; ///< measured at the last step [N]

    /** @brief rigid_body and servo state for checkpoints (10 values). */
    std::vector<double> body_state() const
    {
      return {z_offset,          z_velocity,         body_angle,
              body_rate,         body_force,         body_torque,
              last_body_mass_,   last_body_inertia_, servo_scale,
              last_contact_force};
    }
    void set_body_state(const std::vector<double> &s)
    {
      z_offset = s[0];
      z_velocity = s[1];
      body_angle = s[2];
      body_rate = s[3];
      body_force = s[4];
      body_torque = s[5];
      last_body_mass_ = s[6];
      last_body_inertia_ = s[7];
      if (s.size() >= 10)
        {
          servo_scale = s[8];
          last_contact_force = s[9];
        }
    }

    /** @brief True if the members are integrated by velocity Verlet. */
    bool integrated() const { return kind == Kind::tethered; }

    /**
     * @brief True if the group may put work into the particles: a motion
     * prescribed in time, a load on a free body, or tethers (whose spring
     * energy is not in the solver's budget). Only 'fixed' groups, zero
     * velocities and unloaded bodies held still drive nothing.
     */
    bool drives() const
    {
      const bool twist =
        amplitude != 0.0 || angular_rate != 0.0 || !schedule.empty();
      switch (kind)
        {
          case Kind::fixed:
            return false;
          case Kind::velocity:
            return vx != 0.0 || vy != 0.0 || vz != 0.0;
          case Kind::rotation:
            return twist;
          case Kind::rigid_body:
            // through an elastic cap both the drive and a torque do
            return (translation_free && applied_force != 0.0) ||
                   (rotation_free ? applied_torque != 0.0 : twist) ||
                   (drive_stiffness > 0.0 && applied_torque != 0.0);
          case Kind::tethered:
            return true;
        }
      return true;
    }

    /**
     * @brief rigid_body: resultant axial force and torque on the members
     * from the last force evaluation (plus loads and gravity), then the
     * second half kick of the body. Call after the forces; `time` [s] is
     * the time of the forces (for the load ramp).
     */
    void finish_step(const ParticleArrays &p,
                     const std::vector<unsigned int> &index_of_id,
                     double gravity_z, double dt, double time,
                     bool kick = true);

    /**
     * @brief tethered: adds tether, drag and radial forces to the members;
     * call with the contact forces (and gravity) accumulated. With a
     * target contact force, first updates the servo over the step dt [s].
     */
    void add_forces(ParticleArrays &p,
                    const std::vector<unsigned int> &index_of_id, double dt);

    /// reference positions of the members at t = 0, by global id [m]
    std::vector<std::uint64_t> member_ids;
    std::vector<double> x_ref, y_ref, z_ref;

    /** @brief Angle theta(t) [rad]. */
    double angle(double time) const;
    /** @brief The angle a twist is measured by, at the drive as in the lab
     * (theta(t) for a body driven through drive_stiffness, else the
     * body's angle) [rad]. */
    double measured_angle(double time) const
    {
      return drive_stiffness > 0.0 && !rotation_free ? angle(time) : body_angle;
    }
    /** @brief True if the body's rotation is integrated (free, or driven
     * through a spring). */
    bool rotation_integrated() const
    {
      return rotation_free || drive_stiffness > 0.0;
    }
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
                double time, double dt);

  private:
    /** The rigid body's drift over dt (its rotation prescribed or free). */
    void drift_body(double time, double dt);
    /** The members rotated rigidly by theta about the axis and lifted by dz,
     *  with the rigid-body velocity of the rate and vertical velocity. */
    void place_rotated(ParticleArrays &p,
                       const std::vector<unsigned int> &index_of_id,
                       double theta, double rate, double dz,
                       double vz_body) const;
    double last_body_mass_ = 0.0, last_body_inertia_ = 0.0;

    /// tethered: |x_ref,h - axis| and its unit vector, per member, for the
    /// reference positions and axis they were computed from (a member
    /// whose reference or the axis has changed is recomputed)
    void update_radial_directions();
    std::vector<double> radial_h_, radial_ex_, radial_ey_;
    std::vector<double> radial_of_x_, radial_of_y_;
    double radial_of_axis_x_ = 0.0, radial_of_axis_y_ = 0.0;
  };
} // namespace torshear::dem

#endif
