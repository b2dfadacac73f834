// The twins' noise draws do not depend on the compiler or its standard
// library: the engine is the standard's mt19937_64 (checked against the
// value the C++ standard gives) and the normal deviates are Boost.Random's
// ziggurat, whose draws are pinned here and checked for their moments.
#include "coupling/gap/twins.h"

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

using namespace torshear;

// [rand.predef]: the 10000th output of a default-constructed mt19937_64.
TEST(TwinNoise, EngineIsTheStandardsMt19937_64)
{
  boost::random::mt19937_64 rng;
  std::uint64_t x = 0;
  for (int k = 0; k < 10000; ++k)
    x = rng();
  EXPECT_EQ(x, 9981545732273789042ULL);
}

// Draw order of noisy_truth: the level, then per point the shape (not on
// the first point) and the damping. With unit spreads and a flat truth the
// curve returns the deviates themselves.
TEST(TwinNoise, DrawsArePinned)
{
  gap::ModelCurve truth;
  truth.gamma_percent = {1e-4, 1e-3, 1e-2};
  truth.modulus = {1.0, 1.0, 1.0};
  truth.damping_percent = {0.0, 0.0, 0.0};
  gap::GapNoise noise;
  noise.sd_log_g0 = 1.0;
  noise.sd_shape = {0.0, 0.0, 0.0};
  noise.sd_damping = {1.0, 1.0, 1.0};
  const auto t =
    gap::noisy_truth(truth, noise, coupling::StrainBands{}, 1, "pinned");
  boost::random::mt19937_64 rng(1);
  boost::random::normal_distribution<double> z(0.0, 1.0);
  const double level = z(rng), d0 = z(rng);
  z(rng);
  const double d1 = z(rng);
  EXPECT_EQ(t.modulus[0], std::exp(level));
  EXPECT_EQ(t.damping_percent[0], d0);
  EXPECT_EQ(t.damping_percent[1], d1);
  // the same deviates as g++ 12 and clang++ 14 give with Boost 1.74 (the
  // standard library's normal_distribution gave -0.387 and -0.039)
  EXPECT_NEAR(level, -0.22770229850701265, 1e-15);
  EXPECT_NEAR(d0, -0.25937725029558445, 1e-15);
}

// 2e5 deviates: mean 0 and variance 1 within 4 standard errors
// (SE 0.0022 and 0.0032).
TEST(TwinNoise, DeviatesAreStandardNormal)
{
  boost::random::mt19937_64 rng(11);
  boost::random::normal_distribution<double> z(0.0, 1.0);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k)
    {
      const double v = z(rng);
      sum += v;
      sum2 += v * v;
    }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 4.0 * std::sqrt(1.0 / n));
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0, 4.0 * std::sqrt(2.0 / n));
}
