#include "coupling/analysis/curve_fit.h"

#include "common/errors.h"
#include "coupling/analysis/degradation_models.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace torshear::coupling
{
  namespace internal
  {
    double sum_of_squares(const std::vector<double> &r)
    {
      double s = 0.0;
      for (const double v : r)
        s += v * v;
      return s;
    }

    using Residuals =
      std::function<std::vector<double>(const std::vector<double> &)>;

    /** Forward-difference Jacobian of @p residuals at @p q (residuals
     *  @p rq there), relative step 1e-6. */
    void forward_jacobian(const Residuals &residuals,
                          const std::vector<double> &q,
                          const std::vector<double> &rq, Eigen::MatrixXd &jac)
    {
      for (std::size_t i = 0; i < q.size(); ++i)
        {
          std::vector<double> h = q;
          const double step = 1.0e-6 * std::max(std::abs(q[i]), 1.0e-8);
          h[i] += step;
          const std::vector<double> rh = residuals(h);
          for (std::size_t m = 0; m < rq.size(); ++m)
            jac(m, i) = (rh[m] - rq[m]) / step;
        }
    }

    /** The bounded Levenberg-Marquardt iterate. */
    struct LmState
    {
      std::vector<double> p, r;
      double cost, lambda;
    };

    /** One Levenberg-Marquardt step: up to 20 damping increases until the
     *  cost drops; false when it never does. Sets @p converged once the
     *  relative drop is below 1e-12. */
    bool lm_step(const Residuals &residuals, const Eigen::MatrixXd &jac,
                 const std::vector<double> &lower,
                 const std::vector<double> &upper, LmState &s, bool &converged)
    {
      const std::size_t k = s.p.size(), n = s.r.size();
      const Eigen::MatrixXd jtj = jac.transpose() * jac;
      Eigen::VectorXd g(k);
      for (std::size_t i = 0; i < k; ++i)
        {
          g[i] = 0.0;
          for (std::size_t m = 0; m < n; ++m)
            g[i] += jac(m, i) * s.r[m];
        }
      // a parameter on a bound that the descent direction -g pushes out
      // of the range is held there (its row and column dropped), so the
      // step moves the others instead of being clamped back every time
      std::vector<bool> held(k, false);
      for (std::size_t i = 0; i < k; ++i)
        held[i] = (s.p[i] <= lower[i] && g[i] > 0.0) ||
                  (s.p[i] >= upper[i] && g[i] < 0.0);
      for (int attempt = 0; attempt < 20; ++attempt)
        {
          Eigen::MatrixXd a = jtj;
          for (std::size_t i = 0; i < k; ++i)
            a(i, i) += s.lambda * std::max(jtj(i, i), 1.0e-30);
          Eigen::VectorXd rhs = -g;
          for (std::size_t i = 0; i < k; ++i)
            if (held[i])
              {
                a.row(i).setZero();
                a.col(i).setZero();
                a(i, i) = 1.0;
                rhs[i] = 0.0;
              }
          const Eigen::VectorXd dp = a.ldlt().solve(rhs);
          std::vector<double> trial = s.p;
          for (std::size_t i = 0; i < k; ++i)
            trial[i] = std::min(std::max(trial[i] + dp[i], lower[i]), upper[i]);
          const std::vector<double> rt = residuals(trial);
          const double ct = sum_of_squares(rt);
          if (std::isfinite(ct) && ct < s.cost)
            {
              const double relative = (s.cost - ct) / std::max(s.cost, 1e-300);
              s.p = trial;
              s.r = rt;
              s.cost = ct;
              s.lambda = std::max(s.lambda / 10.0, 1.0e-12);
              if (relative < 1.0e-12)
                converged = true;
              return true;
            }
          s.lambda *= 10.0;
        }
      return false;
    }
  } // namespace internal

  FitResult fit_least_squares(const internal::Residuals &residuals,
                              std::vector<double> p,
                              const std::vector<double> &lower,
                              const std::vector<double> &upper,
                              const unsigned int max_iterations)
  {
    const std::size_t k = p.size();
    for (std::size_t i = 0; i < k; ++i)
      p[i] = std::min(std::max(p[i], lower[i]), upper[i]);
    internal::LmState s{p, residuals(p), 0.0, 1.0e-3};
    const std::size_t n = s.r.size();
    if (n < k)
      throw InputError("a fit of " + std::to_string(k) +
                       " parameters needs at least as many points; got " +
                       std::to_string(n) + ".");
    s.cost = internal::sum_of_squares(s.r);
    FitResult out;
    Eigen::MatrixXd jac(n, k);
    for (out.iterations = 0; out.iterations < max_iterations; ++out.iterations)
      {
        internal::forward_jacobian(residuals, s.p, s.r, jac);
        bool small_change = false;
        if (!internal::lm_step(residuals, jac, lower, upper, s, small_change))
          {
            out.stop = FitStop::no_descent;
            break;
          }
        if (small_change)
          {
            out.stop = FitStop::converged;
            break;
          }
      }
    internal::forward_jacobian(residuals, s.p, s.r, jac);
    out.parameters = s.p;
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < k; ++i)
      {
        const double tol = 1e-9 * std::max(upper[i] - lower[i], 1e-300);
        out.at_bound.push_back(s.p[i] - lower[i] <= tol ||
                               upper[i] - s.p[i] <= tol);
        if (!out.at_bound.back())
          free.push_back(i);
      }
    // the covariance of the free parameters (a bound parameter held)
    Eigen::MatrixXd jac_free(n, free.size());
    for (std::size_t c = 0; c < free.size(); ++c)
      jac_free.col(c) = jac.col(free[c]);
    const Eigen::MatrixXd jtj = jac_free.transpose() * jac_free;
    const std::size_t dof = n - free.size();
    const double s2 = dof > 0 ? s.cost / static_cast<double>(dof) : 0.0;
    const Eigen::MatrixXd cov =
      s2 * jtj.completeOrthogonalDecomposition().pseudoInverse();
    out.standard_errors.assign(k, std::nan(""));
    for (std::size_t c = 0; c < free.size(); ++c)
      out.standard_errors[free[c]] = std::sqrt(std::max(cov(c, c), 0.0));
    out.rms_residual = std::sqrt(s.cost / static_cast<double>(n));
    out.n_points = static_cast<unsigned int>(n);
    return out;
  }

  bool FitResult::any_at_bound() const
  {
    for (const bool b : at_bound)
      if (b)
        return true;
    return false;
  }

  std::vector<double> DegradationFit::all_parameters() const
  {
    std::vector<double> v = modulus.parameters;
    v.insert(v.end(), damping.parameters.begin(), damping.parameters.end());
    return v;
  }

  namespace
  {
    /** Darendeli (a, b free) or Menq (a, b fixed): G/G0 first, then D. */
    void fit_modified_hyperbola(DegradationFit &fit,
                                const std::vector<double> &gamma,
                                const std::vector<double> &ratio,
                                const std::vector<double> &damping)
    {
      const bool free_a = fit.model == DegradationModel::darendeli;
      const double menq_a = fit.fixed_curvature, menq_b = fit.fixed_scaling;
      fit.names = free_a ? std::vector<std::string>{"gamma_r [%]", "a [-]",
                                                    "D_min [%]", "b [-]"} :
                           std::vector<std::string>{"gamma_r [%]", "D_min [%]"};
      auto curve = [&](const std::vector<double> &q) {
        return ModifiedHyperbolic{q[0], free_a ? q[1] : menq_a, 0.0, 1.0};
      };
      fit.modulus = fit_least_squares(
        [&](const std::vector<double> &q) {
          std::vector<double> r;
          const auto m = curve(q);
          for (std::size_t i = 0; i < gamma.size(); ++i)
            r.push_back(m.modulus_ratio(gamma[i]) - ratio[i]);
          return r;
        },
        free_a ? std::vector<double>{0.05, 0.9} : std::vector<double>{0.05},
        free_a ? std::vector<double>{1e-5, 0.3} : std::vector<double>{1e-5},
        free_a ? std::vector<double>{10.0, 1.5} : std::vector<double>{10.0});
      ModifiedHyperbolic m = curve(fit.modulus.parameters);
      fit.damping = fit_least_squares(
        [&](const std::vector<double> &q) {
          ModifiedHyperbolic d = m;
          d.damping_min = q[0];
          d.scaling = free_a ? q[1] : menq_b;
          std::vector<double> r;
          for (std::size_t i = 0; i < gamma.size(); ++i)
            r.push_back(d.damping_percent(gamma[i]) - damping[i]);
          return r;
        },
        free_a ? std::vector<double>{0.8, 0.6} : std::vector<double>{0.8},
        free_a ? std::vector<double>{0.0, 0.0} : std::vector<double>{0.0},
        free_a ? std::vector<double>{20.0, 3.0} : std::vector<double>{20.0});
    }

    /** Hardin-Drnevich: gamma_r on G/G0, then D_max and D_min on D. */
    void fit_hardin_drnevich(DegradationFit &fit,
                             const std::vector<double> &gamma,
                             const std::vector<double> &ratio,
                             const std::vector<double> &damping)
    {
      fit.names = {"gamma_r [%]", "D_max [%]", "D_min [%]"};
      fit.modulus = fit_least_squares(
        [&](const std::vector<double> &q) {
          std::vector<double> r;
          const HardinDrnevich h{q[0], 0.0, 0.0};
          for (std::size_t i = 0; i < gamma.size(); ++i)
            r.push_back(h.modulus_ratio(gamma[i]) - ratio[i]);
          return r;
        },
        {0.05}, {1e-5}, {10.0});
      const double gr = fit.modulus.parameters[0];
      fit.damping = fit_least_squares(
        [&](const std::vector<double> &q) {
          std::vector<double> r;
          const HardinDrnevich h{gr, q[0], q[1]};
          for (std::size_t i = 0; i < gamma.size(); ++i)
            r.push_back(h.damping_percent(gamma[i]) - damping[i]);
          return r;
        },
        {20.0, 0.8}, {0.0, 0.0}, {100.0, 20.0});
    }
  } // namespace

  DegradationFit fit_degradation(const DegradationModel model,
                                 const std::vector<double> &gamma,
                                 const std::vector<double> &ratio,
                                 const std::vector<double> &damping,
                                 const double stress_ratio)
  {
    if (gamma.size() != ratio.size() || gamma.size() != damping.size() ||
        gamma.size() < 3)
      throw InputError("a degradation fit needs at least 3 points with "
                       "strain, G/G0 and D.");
    DegradationFit fit;
    fit.model = model;
    const double n_cycles = 10.0;
    fit.fixed_curvature = 0.86 + 0.1 * std::log10(stress_ratio);
    fit.fixed_scaling = 0.6329 - 0.00566 * std::log(n_cycles);
    if (model == DegradationModel::hardin_drnevich)
      fit_hardin_drnevich(fit, gamma, ratio, damping);
    else
      fit_modified_hyperbola(fit, gamma, ratio, damping);
    return fit;
  }

  void evaluate_fit(const DegradationFit &fit, const double gamma,
                    double &ratio, double &damping)
  {
    const auto &g = fit.modulus.parameters;
    const auto &d = fit.damping.parameters;
    if (fit.model == DegradationModel::hardin_drnevich)
      {
        const HardinDrnevich h{g[0], d[0], d[1]};
        ratio = h.modulus_ratio(gamma);
        damping = h.damping_percent(gamma);
        return;
      }
    const bool free_a = fit.model == DegradationModel::darendeli;
    const ModifiedHyperbolic m{g[0], free_a ? g[1] : fit.fixed_curvature, d[0],
                               free_a ? d[1] : fit.fixed_scaling};
    ratio = m.modulus_ratio(gamma);
    damping = m.damping_percent(gamma);
  }
} // namespace torshear::coupling
