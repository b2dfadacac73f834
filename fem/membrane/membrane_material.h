#ifndef TORSHEAR_FEM_MEMBRANE_MEMBRANE_MATERIAL_H
#define TORSHEAR_FEM_MEMBRANE_MEMBRANE_MATERIAL_H

namespace torshear::fem
{
  /**
   * @brief St Venant-Kirchhoff membrane in plane stress
   * (docs/theory/membrane.md): second Piola-Kirchhoff stress S = lambda_s
   * tr(E) P + 2 mu E from the surface Green-Lagrange strain E, with the
   * plane-stress Lame constant lambda_s = E nu / (1 - nu^2) and the shear
   * modulus mu = E / (2 (1 + nu)). No bending stiffness (a latex sheet).
   */
  struct SvkMembraneMaterial
  {
    double lambda_s;  ///< plane-stress lambda [Pa]
    double mu;        ///< shear modulus [Pa]
    double thickness; ///< reference thickness t [m]
    double density;   ///< [kg/m^3]

    static SvkMembraneMaterial from(const double young_modulus,
                                    const double poisson_ratio,
                                    const double thickness,
                                    const double density)
    {
      return {young_modulus * poisson_ratio /
                (1.0 - poisson_ratio * poisson_ratio),
              young_modulus / (2.0 * (1.0 + poisson_ratio)), thickness,
              density};
    }

    /** @brief In-plane dilatational wave speed sqrt((lambda_s+2mu)/rho). */
    double wave_speed() const;

    /**
     * @brief S (3x3, row-major) from E (3x3, row-major, in the tangent
     * plane of normal n): S = lambda_s tr(E) (I - n n) + 2 mu E.
     */
    void stress(const double *E, const double *n, double *S) const
    {
      const double tr = E[0] + E[4] + E[8];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          S[3 * i + j] = lambda_s * tr * ((i == j ? 1.0 : 0.0) - n[i] * n[j]) +
                         2.0 * mu * E[3 * i + j];
    }
  };
} // namespace torshear::fem

#endif
