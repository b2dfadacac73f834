#ifndef TORSHEAR_DEM_TIME_STEP_H
#define TORSHEAR_DEM_TIME_STEP_H

namespace torshear::dem
{
  /**
   * @brief Rayleigh time step of a sphere (docs/theory/time_step.md, eq. 1):
   * dt_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)).
   * @param[in] radius [m], young_modulus [Pa], poisson_ratio [-],
   *   density [kg/m^3]; returns [s]
   */
  double rayleigh_time_step(double radius, double young_modulus,
                            double poisson_ratio, double density);

  /**
   * @brief Hertz contact duration at impact speed v (eq. 2):
   * t_H = 2.87 (m*^2 / (R* Y*^2 v))^(1/5); returns [s].
   */
  double hertz_contact_time(double m_star, double r_star, double e_star,
                            double impact_speed);
} // namespace torshear::dem

#endif
