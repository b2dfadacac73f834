// Profile metrics and the continuum reference's gamma_r fit on inputs with
// a known answer.
#include "coupling/analysis/profile_metrics.h"
#include "coupling/torsion/continuum_alongside.h"
#include "coupling/torsion/profile_lockin.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;

TEST(ProfileMetrics, LinearTwistHasUnitR2AndFullBand)
{
  std::vector<double> z, t;
  for (int k = 0; k < 10; ++k)
    {
      z.push_back(0.005 + 0.01 * k);
      t.push_back(2e-3 * (0.005 + 0.01 * k) / 0.1);
    }
  EXPECT_NEAR(coupling::linear_r2(z, t), 1.0, 1e-12);
  // 10 % of the top strip's twist is reached at z = 0.0095
  EXPECT_NEAR(coupling::twist_band_height(z, t, 0.1), 0.1 - 0.0095, 1e-12);
  // a parabola is less linear
  std::vector<double> q;
  for (const double v : z)
    q.push_back(v * v * v * v);
  EXPECT_LT(coupling::linear_r2(z, q), 0.95);
}

TEST(ProfileMetrics, LocalisedTwistGivesItsBand)
{
  // no twist below z = 0.05, linear above; 10 % of the top strip's twist
  // (0.0045) is reached, by linear interpolation between the strips at
  // 0.045 (0) and 0.055 (0.005), at z = 0.054
  std::vector<double> z, t;
  for (int k = 0; k < 10; ++k)
    {
      const double zk = 0.005 + 0.01 * k;
      z.push_back(zk);
      t.push_back(zk > 0.05 ? (zk - 0.05) : 0.0);
    }
  EXPECT_NEAR(coupling::twist_band_height(z, t, 0.1), 0.1 - 0.054, 1e-12);
}

TEST(ProfileMetrics, TorqueFractionOfUniformStress)
{
  // tau uniform over the section: T(r) proportional to r^3, so
  // T(0.8 R)/T(R) = 0.512
  std::vector<double> r, t;
  for (int k = 1; k <= 20; ++k)
    {
      r.push_back(0.025 * k / 20.0);
      t.push_back(std::pow(r.back(), 3));
    }
  EXPECT_NEAR(coupling::torque_fraction(r, t, 0.02), 0.512, 1e-12);
}

TEST(ContinuumAlongside, FitsTheHyperbolicReferenceStrain)
{
  const double gr = 4.2e-4;
  std::vector<double> g{1e-6, 4e-6, 1e-5, 4e-5, 1e-4, 4e-4};
  std::vector<double> ratio;
  for (const double x : g)
    ratio.push_back(1.0 / (1.0 + x / gr));
  EXPECT_NEAR(coupling::fit_reference_strain(g, ratio, 1.0) / gr, 1.0, 1e-6);
  EXPECT_EQ(coupling::fit_reference_strain({1e-5}, {0.9}, 7.0), 7.0);
}

// The in-phase amplitude of a drifting, offset sinusoid with a quadrature
// part: a, exactly (the fit holds the four terms).
TEST(ProfileLockin, InPhaseAmplitudeIgnoresDriftOffsetAndQuadrature)
{
  const double period = 0.004, t0 = 0.02, w = 2 * M_PI / period;
  std::vector<double> t, y;
  for (int k = 0; k <= 400; ++k)
    {
      const double s = t0 + 2 * period * k / 400.0;
      t.push_back(s);
      y.push_back(3.0 + 50.0 * (s - t0) + 1.7e-5 * std::sin(w * (s - t0)) +
                  4e-6 * std::cos(w * (s - t0)));
    }
  // samples before t0 (another amplitude) are left out
  t.insert(t.begin(), 0.0);
  y.insert(y.begin(), 1e3);
  EXPECT_NEAR(coupling::in_phase_amplitude(t, y, t0, period, 2), 1.7e-5, 1e-12);
  EXPECT_TRUE(std::isnan(coupling::in_phase_amplitude(t, y, 1.0, period, 2)));
}
