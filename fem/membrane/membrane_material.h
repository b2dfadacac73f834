#ifndef TORSHEAR_FEM_MEMBRANE_MEMBRANE_MATERIAL_H
#define TORSHEAR_FEM_MEMBRANE_MEMBRANE_MATERIAL_H

#include <cmath>

namespace torshear::fem
{
  /** @brief What the membrane does under compression. */
  enum class Wrinkling : unsigned char
  {
    none,         ///< carries compressive stress (the elastic sheet)
    tension_field ///< wrinkles: compressive principal stresses are zero
  };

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
    Wrinkling wrinkling = Wrinkling::none;

    static SvkMembraneMaterial from(const double young_modulus,
                                    const double poisson_ratio,
                                    const double thickness,
                                    const double density)
    {
      return {young_modulus * poisson_ratio /
                (1.0 - poisson_ratio * poisson_ratio),
              young_modulus / (2.0 * (1.0 + poisson_ratio)), thickness, density,
              Wrinkling::none};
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
      if (wrinkling == Wrinkling::tension_field)
        tension_only(S);
    }

    /**
     * @brief The tension field of a sheet without bending stiffness
     * (docs/theory/membrane.md, "Wrinkling"): S's negative principal values
     * set to zero, S = s1 n n^T when one is negative (wrinkled, taut along
     * n), S = 0 when both are (slack). The signs of S's principal values
     * are the Cauchy stress's (S and sigma are congruent).
     */
    static void tension_only(double *S)
    {
      const double m = 0.5 * (S[0] + S[1]);
      const double r = std::hypot(0.5 * (S[0] - S[1]), S[2]);
      const double s1 = m + r, s2 = m - r;
      if (s2 >= 0.0)
        return;
      if (s1 <= 0.0)
        {
          S[0] = S[1] = S[2] = 0.0;
          return;
        }
      // the eigenvector of s1: (S12, s1 - S11) or (s1 - S22, S12)
      double n1 = S[2], n2 = s1 - S[0];
      if (n1 == 0.0 && n2 == 0.0)
        {
          n1 = s1 - S[1];
          n2 = S[2];
        }
      const double l2 = n1 * n1 + n2 * n2;
      if (!(l2 > 0.0)) // S = s1 I: not reached with s2 < 0
        return;
      S[0] = s1 * n1 * n1 / l2;
      S[1] = s1 * n2 * n2 / l2;
      S[2] = s1 * n1 * n2 / l2;
    }
  };
} // namespace torshear::fem

#endif
