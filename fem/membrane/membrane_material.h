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
     * @brief S from E in an orthonormal tangent basis, both as (11, 22, 12):
     * S = lambda_s tr(E) I + 2 mu E.
     */
    void stress(const double *E, double *S) const
    {
      const double tr = lambda_s * (E[0] + E[1]);
      S[0] = tr + 2.0 * mu * E[0];
      S[1] = tr + 2.0 * mu * E[1];
      S[2] = 2.0 * mu * E[2];
    }
  };
} // namespace torshear::fem

#endif
