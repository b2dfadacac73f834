#ifndef TORSHEAR_COUPLING_ANALYSIS_CURVE_FIT_H
#define TORSHEAR_COUPLING_ANALYSIS_CURVE_FIT_H

#include "common/keywords.h"

#include <functional>
#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief Result of a nonlinear least-squares fit. */
  /** @brief Why a least-squares fit stopped. */
  enum class FitStop
  {
    converged,      ///< the cost fell by less than 1e-12 relative in a step
    no_descent,     ///< 20 damping increases found no lower cost: a minimum
                    ///< to the accuracy of the Jacobian, or a bound
    iteration_limit ///< max_iterations steps, still descending: not converged
  };

  inline constexpr KeywordTable<FitStop, 3> fit_stop_keywords{
    {{FitStop::converged, "converged"},
     {FitStop::no_descent, "no_descent"},
     {FitStop::iteration_limit, "iteration_limit"}}};

  struct FitResult
  {
    std::vector<double> parameters;
    /// sqrt(diag(s^2 (J_f^T J_f)^-1)) over the free parameters J_f; NaN for
    /// a parameter at its bound (the linearised covariance does not hold
    /// there: the bound, not the data, fixes it)
    std::vector<double> standard_errors;
    std::vector<bool> at_bound; ///< within 1e-9 of the range of a bound
    double rms_residual = 0.0;  ///< sqrt(RSS / n)
    unsigned int n_points = 0;
    unsigned int iterations = 0;
    FitStop stop = FitStop::iteration_limit;
    /** converged or no_descent: a minimum; iteration_limit is not. */
    bool at_minimum() const { return stop != FitStop::iteration_limit; }
    bool any_at_bound() const;
  };

  /**
   * @brief Levenberg-Marquardt on residuals r(p) (numerical Jacobian,
   * Eigen), parameters kept in [lower, upper]. Uncertainty from the
   * linearised covariance s^2 (J^T J)^-1, s^2 = RSS / (n - k).
   * @param[in] residuals maps parameters to the residual vector
   */
  FitResult fit_least_squares(
    const std::function<std::vector<double>(const std::vector<double> &)>
      &residuals,
    std::vector<double> start, const std::vector<double> &lower,
    const std::vector<double> &upper, unsigned int max_iterations = 200);

  /** @brief The degradation models a curve can be fitted with
   *  (docs/theory/degradation_models.md). */
  enum class DegradationModel
  {
    darendeli,      ///< modified hyperbola, curvature a and scaling b free
    menq,           ///< the same, a and b from Menq's pressure laws
    hardin_drnevich ///< hyperbola, D = D_max (1 - G/G0) + D_min
  };

  inline constexpr KeywordTable<DegradationModel, 3> degradation_model_keywords{
    {{DegradationModel::darendeli, "darendeli"},
     {DegradationModel::menq, "menq"},
     {DegradationModel::hardin_drnevich, "hardin_drnevich"}}};

  /** @brief A fitted degradation model of one curve. */
  struct DegradationFit
  {
    DegradationModel model = DegradationModel::darendeli;
    /** The model's .prm keyword. */
    const char *model_name() const
    {
      return keyword_of(degradation_model_keywords, model);
    }
    std::vector<std::string> names; ///< parameter names (with units)
    FitResult modulus, damping;     ///< G/G0 fit, then D fit
    double fixed_curvature = 1.0;   ///< Menq's a from its pressure law [-]
    double fixed_scaling = 1.0;     ///< Menq's b at N = 10 [-]
    std::vector<double> all_parameters() const;
  };

  /**
   * @brief Fits a model to G/G0(gamma) and D(gamma) (strain and damping in
   * percent). Residuals: G/G0 in absolute terms, D in percentage points.
   * Menq: a fixed by its pressure law at `stress_ratio`, b from N = 10.
   */
  DegradationFit fit_degradation(DegradationModel model,
                                 const std::vector<double> &gamma_percent,
                                 const std::vector<double> &modulus_ratio,
                                 const std::vector<double> &damping_percent,
                                 double stress_ratio);

  /** @brief Evaluates a fit: G/G0 and D [%] at gamma [%]. */
  void evaluate_fit(const DegradationFit &fit, double gamma_percent,
                    double &modulus_ratio, double &damping_percent);
} // namespace torshear::coupling

#endif
