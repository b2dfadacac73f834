#ifndef TORSHEAR_DEM_CONTACT_MODELS_KINEMATICS_H
#define TORSHEAR_DEM_CONTACT_MODELS_KINEMATICS_H

namespace torshear::dem
{
  /**
   * @brief Geometry and relative motion of one contact, as seen from
   * particle i (docs/theory/contact_hertz_mindlin.md, section 2).
   *
   * The unit normal n points from partner j to i; the overlap is
   * delta = r_i + r_j - |x_i - x_j| > 0. Velocities are those of the
   * contact point of i relative to that of j.
   */
  struct Kinematics
  {
    double nx, ny, nz;       ///< unit normal, j -> i [-]
    double overlap;          ///< delta [m]
    double r_star;           ///< effective radius R* [m]
    double m_star;           ///< effective mass m* [kg]
    double normal_velocity;  ///< v_rel . n, > 0 when separating [m/s]
    double vtx, vty, vtz;    ///< tangential relative velocity [m/s]
    double wrx, wry, wrz;    ///< relative angular velocity w_i - w_j [rad/s]
    double lever_i, lever_j; ///< centre to contact plane distances [m]
  };

  /** @brief Force and torques of one contact, plus energy terms. */
  struct PairForce
  {
    double fx, fy, fz;        ///< force on i (on j: minus this) [N]
    double tix, tiy, tiz;     ///< torque on i [N m]
    double tjx, tjy, tjz;     ///< torque on j [N m]
    double elastic_energy;    ///< stored in the contact [J]
    double dissipated_energy; ///< dissipated during this step [J]
  };

  /** @brief Result of a normal force policy. */
  struct NormalResult
  {
    double elastic_force;  ///< magnitude of the elastic part [N]
    double stiffness;      ///< tangent stiffness S_n = dF/d delta [N/m]
    double elastic_energy; ///< [J]
  };

  /** @brief Result of a tangential force policy. */
  struct TangentialResult
  {
    double fx, fy, fz;        ///< tangential force on i [N]
    double elastic_energy;    ///< [J]
    double dissipated_energy; ///< during this step [J]
  };

  /** @brief Result of a rolling resistance policy. */
  struct RollingResult
  {
    double mx, my, mz;        ///< rolling torque on i (on j: minus) [N m]
    double dissipated_energy; ///< during this step [J]
  };
} // namespace torshear::dem

#endif
