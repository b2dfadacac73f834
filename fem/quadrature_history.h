#ifndef TORSHEAR_FEM_QUADRATURE_HISTORY_H
#define TORSHEAR_FEM_QUADRATURE_HISTORY_H

namespace torshear::fem
{
  /**
   * @brief State of the Masing law at one quadrature point: the shear
   * strain vector (gamma_r_theta, gamma_theta_z) and stress of the last
   * converged step, the current reversal point and the largest strain
   * magnitude reached on the backbone.
   */
  struct QuadratureHistory
  {
    double g0 = 0.0;    ///< small-strain modulus here [Pa]
    bool virgin = true; ///< on the backbone
    double reversal_strain[2] = {0.0, 0.0};
    double reversal_stress[2] = {0.0, 0.0}; ///< [Pa]
    double strain[2] = {0.0, 0.0};          ///< last converged [-]
    double stress[2] = {0.0, 0.0};          ///< last converged [Pa]
    double max_strain = 0.0;                ///< largest |gamma| on the backbone
  };
} // namespace torshear::fem

#endif
