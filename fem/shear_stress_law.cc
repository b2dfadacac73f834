#include "fem/shear_stress_law.h"

#include "common/errors.h"
#include "fem/fem_errors.h"

#include <cmath>

namespace torshear::fem
{
  ShearStressLaw::ShearStressLaw(const Kind kind, const double reference_strain,
                                 const double curvature)
    : kind_(kind)
    , reference_strain_(reference_strain)
    , curvature_(kind == Kind::hardin_drnevich ? 1.0 : curvature)
  {}

  double ShearStressLaw::backbone(const double g0, const double x) const
  {
    if (kind_ == Kind::elastic)
      return g0 * x;
    return g0 * x /
           (1.0 + std::pow(std::abs(x) / reference_strain_, curvature_));
  }

  double ShearStressLaw::backbone_slope(const double g0, const double x) const
  {
    if (kind_ == Kind::elastic)
      return g0;
    const double q = std::pow(std::abs(x) / reference_strain_, curvature_);
    return g0 * (1.0 + (1.0 - curvature_) * q) / ((1.0 + q) * (1.0 + q));
  }

  bool ShearStressLaw::reverses(const QuadratureHistory &h,
                                const double s[2]) const
  {
    // the branch heads from the reversal point (origin if virgin) to the
    // last converged strain; a step back against it is a reversal
    const double d0 = h.strain[0] - h.reversal_strain[0];
    const double d1 = h.strain[1] - h.reversal_strain[1];
    const double i0 = s[0] - h.strain[0], i1 = s[1] - h.strain[1];
    return d0 * i0 + d1 * i1 < 0.0;
  }

  void ShearStressLaw::evaluate(const QuadratureHistory &h, const double s[2],
                                double t[2], double c[4]) const
  {
    if (kind_ == Kind::elastic)
      {
        t[0] = h.g0 * s[0];
        t[1] = h.g0 * s[1];
        c[0] = c[3] = h.g0;
        c[1] = c[2] = 0.0;
        return;
      }
    bool virgin = h.virgin;
    double rs[2] = {h.reversal_strain[0], h.reversal_strain[1]};
    double rt[2] = {h.reversal_stress[0], h.reversal_stress[1]};
    if (reverses(h, s))
      {
        virgin = false;
        rs[0] = h.strain[0];
        rs[1] = h.strain[1];
        rt[0] = h.stress[0];
        rt[1] = h.stress[1];
      }
    // rule 4: a branch that passes the largest backbone strain rejoins it
    if (!virgin && std::hypot(s[0], s[1]) > h.max_strain &&
        s[0] * (s[0] - rs[0]) + s[1] * (s[1] - rs[1]) > 0.0)
      virgin = true;
    double d[2], base[2] = {0.0, 0.0}, scale = 1.0;
    if (virgin)
      {
        d[0] = s[0];
        d[1] = s[1];
      }
    else
      {
        // eq. (9): tau = tau_rev + 2 F(|d| / 2) d / |d|, d = gamma - gamma_rev
        d[0] = s[0] - rs[0];
        d[1] = s[1] - rs[1];
        base[0] = rt[0];
        base[1] = rt[1];
        scale = 2.0;
      }
    const double u = std::hypot(d[0], d[1]);
    if (u < 1e-300)
      {
        t[0] = base[0];
        t[1] = base[1];
        c[0] = c[3] = h.g0;
        c[1] = c[2] = 0.0;
        return;
      }
    const double e[2] = {d[0] / u, d[1] / u};
    const double f = scale * backbone(h.g0, u / scale);
    const double fp = backbone_slope(h.g0, u / scale);
    t[0] = base[0] + f * e[0];
    t[1] = base[1] + f * e[1];
    // eq. (8): C = F' e e^T + (f / u) (I - e e^T)
    const double s_over_u = f / u;
    c[0] = fp * e[0] * e[0] + s_over_u * (1.0 - e[0] * e[0]);
    c[1] = c[2] = (fp - s_over_u) * e[0] * e[1];
    c[3] = fp * e[1] * e[1] + s_over_u * (1.0 - e[1] * e[1]);
  }

  void ShearStressLaw::commit(QuadratureHistory &h, const double s[2]) const
  {
    double t[2], c[4];
    evaluate(h, s, t, c);
    if (kind_ != Kind::elastic)
      {
        if (reverses(h, s))
          {
            h.virgin = false;
            h.reversal_strain[0] = h.strain[0];
            h.reversal_strain[1] = h.strain[1];
            h.reversal_stress[0] = h.stress[0];
            h.reversal_stress[1] = h.stress[1];
          }
        const double m = std::hypot(s[0], s[1]);
        if (!h.virgin && m > h.max_strain &&
            s[0] * (s[0] - h.reversal_strain[0]) +
                s[1] * (s[1] - h.reversal_strain[1]) >
              0.0)
          {
            h.virgin = true;
            h.reversal_strain[0] = h.reversal_strain[1] = 0.0;
            h.reversal_stress[0] = h.reversal_stress[1] = 0.0;
          }
        if (h.virgin)
          h.max_strain = std::max(h.max_strain, m);
      }
    h.strain[0] = s[0];
    h.strain[1] = s[1];
    h.stress[0] = t[0];
    h.stress[1] = t[1];
  }

  double ShearStressLaw::masing_damping(const double g0, const double x) const
  {
    // Simpson's rule for int_0^x F, 2000 intervals
    const unsigned int n = 2000;
    double integral = 0.0;
    for (unsigned int k = 0; k <= n; ++k)
      {
        const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        integral += w * backbone(g0, x * k / n);
      }
    integral *= x / (3.0 * n);
    const double fx = backbone(g0, x);
    return (8.0 * integral - 4.0 * x * fx) / (2.0 * M_PI * x * fx);
  }
} // namespace torshear::fem
