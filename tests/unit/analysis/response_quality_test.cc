// The quality gate's measure of a response run: zero for steady periodic
// loops with drift, the noise-to-signal ratio for white noise, order one
// for a step of the torque (a rearrangement of the packing).
#include "coupling/analysis/response_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using torshear::coupling::unsteadiness;

namespace
{
  constexpr double period = 0.01, t0 = 0.035;
  constexpr unsigned int cycles = 2, harmonics = 5;

  struct Record
  {
    std::vector<double> t, y;
  };

  // a loop of three harmonics (amplitude 110 Pa), an offset and a drift
  Record steady(const unsigned int per_cycle = 200)
  {
    Record r;
    const double w = 2.0 * M_PI / period;
    for (unsigned int k = 0; k <= cycles * per_cycle; ++k)
      {
        const double t = t0 + period * k / per_cycle, s = t - t0;
        r.t.push_back(t);
        r.y.push_back(40.0 + 900.0 * s + 110.0 * std::sin(w * s) +
                      25.0 * std::cos(w * s) + 8.0 * std::sin(3.0 * w * s) -
                      3.0 * std::cos(2.0 * w * s));
      }
    return r;
  }
} // namespace

TEST(ResponseQuality, SteadyLoopWithDriftIsZero)
{
  const auto r = steady();
  EXPECT_LT(unsteadiness(r.t, r.y, t0, period, cycles, harmonics), 1e-10);
  // samples outside the window do not count
  auto wider = r;
  wider.t.insert(wider.t.begin(), t0 - 0.004);
  wider.y.insert(wider.y.begin(), 1e6);
  EXPECT_LT(unsteadiness(wider.t, wider.y, t0, period, cycles, harmonics),
            1e-10);
}

TEST(ResponseQuality, WhiteNoiseGivesItsRatioToTheFundamental)
{
  auto r = steady(2000);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 11.0);
  for (auto &y : r.y)
    y += noise(rng);
  const double u = unsteadiness(r.t, r.y, t0, period, cycles, harmonics);
  // amplitude sqrt(110^2 + 25^2) = 112.8; 4001 samples, 12 parameters fitted:
  // the residual RMS is 11 sqrt(1 - 12/4001) within a few percent
  EXPECT_NEAR(u, 11.0 / std::hypot(110.0, 25.0), 0.05 * 11.0 / 112.8);
}

TEST(ResponseQuality, StepOfTheTorqueIsFlagged)
{
  // the packing rearranges half-way through: the torque drops by 200 Pa
  auto r = steady();
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] > t0 + 1.1 * period)
      r.y[k] -= 200.0;
  const double u = unsteadiness(r.t, r.y, t0, period, cycles, harmonics);
  // a step of height h half-way fitted by a line leaves an RMS of h / 4
  // (variance h^2/4 less the line's 3 h^2/16); the drive's harmonics are
  // even in the two-cycle window and take little of it: about 50 Pa
  // against 113 Pa
  EXPECT_GT(u, 0.25);
  EXPECT_LT(u, 1.0);
}

TEST(ResponseQuality, TooFewSamplesIsNaN)
{
  Record r;
  for (int k = 0; k < 10; ++k)
    {
      r.t.push_back(t0 + period * cycles * k / 9.0);
      r.y.push_back(std::sin(2.0 * M_PI * k / 9.0));
    }
  EXPECT_TRUE(
    std::isnan(unsteadiness(r.t, r.y, t0, period, cycles, harmonics)));
  EXPECT_TRUE(std::isnan(unsteadiness(r.t, r.y, t0, 0.0, cycles, harmonics)));
}
