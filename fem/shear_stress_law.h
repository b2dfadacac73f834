#ifndef TORSHEAR_FEM_SHEAR_STRESS_LAW_H
#define TORSHEAR_FEM_SHEAR_STRESS_LAW_H

#include "common/keywords.h"

#include "fem/quadrature_history.h"

#include <string>

namespace torshear::fem
{
  /**
   * @brief Shear stress of the torsion problem as a function of the shear
   * strain vector gamma = r grad(psi) (docs/theory/continuum_torsion.md,
   * eqs. 6-10): linear elastic, or a hyperbolic backbone F with Masing
   * unloading/reloading applied to the strain vector along its path.
   */
  class ShearStressLaw
  {
  public:
    enum class Kind
    {
      elastic,
      hardin_drnevich,
      darendeli
    };

    ShearStressLaw(Kind kind, double reference_strain, double curvature);
    /** @brief The .prm keywords of the laws ('continuum/material/law'). */
    static constexpr KeywordTable<Kind, 3> keywords{
      {{Kind::elastic, "elastic"},
       {Kind::hardin_drnevich, "hardin_drnevich"},
       {Kind::darendeli, "darendeli"}}};

    /** @brief Backbone F(x) = G0 x / (1 + (x / gamma_r)^a), eq. (6) [Pa]. */
    double backbone(double g0, double x) const;
    /** @brief dF/dx [Pa]. */
    double backbone_slope(double g0, double x) const;

    /**
     * @brief Stress and tangent for a trial strain, given the history of
     * the last converged step (not modified).
     * @param[out] stress [Pa], tangent 2 x 2 row-major [Pa]
     */
    void evaluate(const QuadratureHistory &h, const double strain[2],
                  double stress[2], double tangent[4]) const;

    /** @brief Commits a converged strain: reversal detection, eq. (10). */
    void commit(QuadratureHistory &h, const double strain[2]) const;

    /**
     * @brief Masing damping ratio of the backbone at amplitude x, by
     * quadrature: D = (8 int_0^x F - 4 x F(x)) / (2 pi x F(x)), eq. (11).
     */
    double masing_damping(double g0, double x) const;

  private:
    /** Reversal for a trial step from the converged state? */
    bool reverses(const QuadratureHistory &h, const double strain[2]) const;

    Kind kind_;
    double reference_strain_;
    double curvature_;
  };
} // namespace torshear::fem

#endif
