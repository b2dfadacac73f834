#include "coupling/analysis/curve_fit.h"
#include "coupling/analysis/degradation_models.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear::coupling;

// Darendeli (2001), clean sand PI = 0, OCR = 1, 1 atm: gamma_r = 0.0352 %,
// D_min = 0.80 % at 1 Hz, b = 0.619 at N = 10 (science notes 3.2).
TEST(Darendeli, CleanSandAtOneAtmosphere)
{
  const auto m = darendeli_parameters(0.0, 1.0, 1.0, 1.0, 10.0);
  EXPECT_NEAR(m.reference_strain, 0.0352, 1e-6);
  EXPECT_NEAR(m.damping_min, 0.8005, 1e-6);
  // 0.6329 - 0.0057 ln 10 = 0.6198; printed as 0.619 (pystrata codes
  // phi_12 = -0.00566): tolerance 1e-3
  EXPECT_NEAR(m.scaling, 0.619, 1e-3);
  EXPECT_NEAR(m.curvature, 0.919, 1e-12);
  EXPECT_DOUBLE_EQ(m.modulus_ratio(m.reference_strain), 0.5);
}

// Masing closed form (science notes 3.5): x = 0.01 -> 0.211 %,
// 0.1 -> 2.02 %, 1 -> 14.5 %, 10 -> 42.8 %; Darendeli's D_M,a=1 is the same.
TEST(Masing, HyperbolicClosedFormValues)
{
  const double x[4] = {0.01, 0.1, 1.0, 10.0}, d[4] = {0.211, 2.02, 14.5, 42.8};
  for (int k = 0; k < 4; ++k)
    {
      EXPECT_NEAR(100.0 * masing_damping_closed_form(x[k]), d[k], 0.006 * d[k]);
      EXPECT_NEAR(masing_damping_hyperbolic(x[k] * 0.05, 0.05),
                  100.0 * masing_damping_closed_form(x[k]), 1e-9);
    }
  EXPECT_NEAR(masing_damping(0.05, 0.05, 1.0),
              masing_damping_hyperbolic(0.05, 0.05), 1e-3 * 14.5);
}

// Menq (2003) for uniform glass beads, Cu = 1.1, D50 = 0.5 ... 1 mm at
// 100 kPa: gamma_r ~ 0.113 %, a ~ 0.86, D_min ~ 0.56 - 0.69 % (notes 3.2).
TEST(Menq, UniformBeadsAtOneHundredKilopascal)
{
  const double s = 100.0 / 101.3;
  const auto fine = menq_parameters(1.1, 0.5, s, 10.0);
  const auto coarse = menq_parameters(1.1, 1.0, s, 10.0);
  EXPECT_NEAR(fine.reference_strain, 0.113, 0.001);
  EXPECT_NEAR(fine.curvature, 0.86, 0.001);
  EXPECT_NEAR(fine.damping_min, 0.69, 0.01);
  EXPECT_NEAR(coarse.damping_min, 0.56, 0.01);
}

TEST(HardinDrnevich, HalfModulusAtReferenceStrain)
{
  const HardinDrnevich h{0.05, 20.0, 1.0};
  EXPECT_DOUBLE_EQ(h.modulus_ratio(0.05), 0.5);
  EXPECT_DOUBLE_EQ(h.damping_percent(0.05), 11.0);
}

// The fit recovers the parameters of a synthetic Darendeli curve with
// deterministic pseudo-noise, each within 3 standard errors.
TEST(CurveFit, RecoversSyntheticDarendeliParameters)
{
  const ModifiedHyperbolic truth{0.06, 0.85, 0.7, 0.9};
  std::vector<double> g, r, d;
  for (int k = 0; k < 30; ++k)
    {
      const double gamma = std::pow(10.0, -4.0 + 3.0 * k / 29.0);
      const double e1 = 0.01 * std::sin(7.3 * k), e2 = 0.1 * std::cos(5.1 * k);
      g.push_back(gamma);
      r.push_back(truth.modulus_ratio(gamma) + e1);
      d.push_back(truth.damping_percent(gamma) + e2);
    }
  const auto fit = fit_degradation(DegradationModel::darendeli, g, r, d, 1.0);
  const auto p = fit.all_parameters();
  const double expected[4] = {0.06, 0.85, 0.7, 0.9};
  std::vector<double> se = fit.modulus.standard_errors;
  se.insert(se.end(), fit.damping.standard_errors.begin(),
            fit.damping.standard_errors.end());
  for (int k = 0; k < 4; ++k)
    {
      EXPECT_GT(se[k], 0.0);
      EXPECT_LT(std::abs(p[k] - expected[k]), 3.0 * se[k] + 1e-12)
        << fit.names[k] << " " << p[k] << " +- " << se[k];
    }
  EXPECT_LT(fit.modulus.rms_residual, 0.012);
}

// A parameter whose optimum lies beyond its bound ends on the bound, is
// flagged, and has no standard error; the free one keeps its own (the
// straight line y = 2 x - 1 fitted with the intercept kept >= 0).
TEST(CurveFit, ParameterAtItsBoundIsFlaggedAndHasNoStandardError)
{
  std::vector<double> x, y;
  for (int k = 0; k < 10; ++k)
    {
      x.push_back(k);
      y.push_back(2.0 * k - 1.0 + 0.01 * std::sin(3.0 * k));
    }
  const auto fit = fit_least_squares(
    [&](const std::vector<double> &q) {
      std::vector<double> r;
      for (std::size_t i = 0; i < x.size(); ++i)
        r.push_back(q[0] * x[i] + q[1] - y[i]);
      return r;
    },
    {1.0, 1.0}, {0.0, 0.0}, {10.0, 10.0});
  ASSERT_EQ(fit.at_bound.size(), 2u);
  EXPECT_FALSE(fit.at_bound[0]);
  EXPECT_TRUE(fit.at_bound[1]);
  EXPECT_TRUE(fit.any_at_bound());
  EXPECT_EQ(fit.parameters[1], 0.0);
  EXPECT_TRUE(std::isnan(fit.standard_errors[1]));
  EXPECT_GT(fit.standard_errors[0], 0.0);
  EXPECT_TRUE(fit.at_minimum());
}

// A fit stopped by the iteration limit while still descending says so.
TEST(CurveFit, IterationLimitIsNotAMinimum)
{
  const auto residuals = [](const std::vector<double> &q) {
    // Rosenbrock as residuals: slow along its valley
    return std::vector<double>{10.0 * (q[1] - q[0] * q[0]), 1.0 - q[0]};
  };
  const auto cut =
    fit_least_squares(residuals, {-1.2, 1.0}, {-5.0, -5.0}, {5.0, 5.0}, 2);
  EXPECT_EQ(cut.stop, FitStop::iteration_limit);
  EXPECT_FALSE(cut.at_minimum());
  const auto full =
    fit_least_squares(residuals, {-1.2, 1.0}, {-5.0, -5.0}, {5.0, 5.0}, 500);
  EXPECT_TRUE(full.at_minimum());
  EXPECT_NEAR(full.parameters[0], 1.0, 1e-6);
  EXPECT_NEAR(full.parameters[1], 1.0, 1e-6);
}
