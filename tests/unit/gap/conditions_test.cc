// Fitting several conditions at once (e.g. two confining pressures): two
// effects that move one condition alike and another differently are told
// apart only when both conditions are fitted, and the sums over the
// conditions add up to the single-condition numbers.
#include "analytic_gap_library.h"
#include "common/errors.h"
#include "coupling/gap/identifiability.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;
using namespace analytic_gap;

namespace
{
  // an effect that scales G0 by g(v) on the analytic model
  gap::EffectResponse level_effect(const std::string &name, const double power)
  {
    gap::EffectResponse r;
    r.spec.name = name;
    r.spec.baseline = 1.0;
    r.spec.low = 0.5;
    r.spec.high = 1.0;
    for (int k = 0; k <= 10; ++k)
      {
        const double v = 0.5 + 0.05 * k;
        r.values.push_back(v);
        r.curves.push_back(hyperbolic(std::pow(v, power), 0.02, 1.0));
      }
    return r;
  }

  // condition 1: "plain" and "pressure" both scale G0 by v; condition 2
  // (another confinement): "plain" by v, "pressure" by v^2, as a spring
  // whose share grows with the soil's stiffness
  gap::ResponseLibrary condition(const double pressure_power)
  {
    gap::ResponseLibrary l;
    l.model = "analytic";
    l.baseline = hyperbolic(1.0, 0.02, 1.0);
    l.effects.push_back(level_effect("pressure", pressure_power));
    l.effects.push_back(level_effect("plain", 1.0));
    l.effects.push_back(response("reference strain", 0.02, 0.01, 0.05, 1));
    return l;
  }

  const std::vector<std::string> candidates{"pressure", "plain",
                                            "reference strain"};
  std::vector<bool> held_out()
  {
    return {false, true, false, true, false, false};
  }

  gap::TwinCase plain_twin(const double v, const bool second)
  {
    gap::TwinCase t;
    t.planted = "plain";
    t.value = v;
    t.truth = hyperbolic(v, 0.02, 1.0);
    if (second)
      t.other_truths.push_back(hyperbolic(v, 0.02, 1.0));
    return t;
  }
} // namespace

TEST(GapConditions, OneConditionCannotTellTwoEffectsThatMoveItAlike)
{
  const coupling::StrainBands bands;
  const auto n = noise(0.03, 0.3);
  const auto lib = condition(1.0);
  const gap::FitNoise fit{n, n, false};
  const auto id = gap::identifiability(lib, candidates, plain_twin(0.7, false),
                                       fit, n, bands, held_out());
  ASSERT_EQ(id.nearest().effect, "pressure");
  EXPECT_NEAR(id.nearest().delta, 0.0, 1e-12);
  EXPECT_NEAR(id.nearest().p_beaten, 0.5, 1e-12);
}

TEST(GapConditions, ASecondConditionSeparatesThemAndTheSumsAdd)
{
  const coupling::StrainBands bands;
  const auto n = noise(0.03, 0.3);
  const auto c1 = condition(1.0), c2 = condition(2.0);
  const std::vector<const gap::ResponseLibrary *> both{&c1, &c2};
  const gap::FitNoise fit{n, n, false};
  const auto one = gap::identifiability(c1, candidates, plain_twin(0.7, false),
                                        fit, n, bands, held_out());
  const auto two = gap::identifiability(both, candidates, plain_twin(0.7, true),
                                        fit, n, bands, held_out());
  // the truth is the same at both: detection adds residual by residual
  EXPECT_EQ(two.n, 2 * one.n);
  EXPECT_NEAR(two.chi2_baseline, 2.0 * one.chi2_baseline,
              1e-9 * one.chi2_baseline);
  const double l = std::log(0.7) / 0.03; // the planted level in SDs
  EXPECT_NEAR(two.chi2_baseline, 2.0 * l * l, 1e-6);
  // "pressure" fitted on both: ln v at the first and 2 ln v at the second
  // cannot both be ln 0.7 = L; the least squares ln v = 0.6 L leaves -0.4 L
  // and 0.2 L, chi2 0.2 (L / 0.03)^2 = 28.3 (grid of 401 values and the
  // library's linear interpolation: within 0.2); under noise the pair's
  // difference has SD 2 sqrt(delta), so P = Phi(sqrt(delta) / 2)
  ASSERT_EQ(two.nearest().effect, "pressure");
  EXPECT_NEAR(two.nearest().delta, 0.2 * l * l, 0.2);
  EXPECT_NEAR(two.nearest().p_beaten,
              0.5 * std::erfc(-std::sqrt(0.2 * l * l) / 2.0 / std::sqrt(2.0)),
              0.002);

  // under noise: each twin of 20 draws names what was planted, both ways
  // (P 0.996 each for "plain"; 18 or fewer of 20: P 0.003)
  unsigned int plain_first = 0, pressure_first = 0;
  gap::TwinCase pressure;
  pressure.planted = "pressure";
  pressure.value = 0.7;
  pressure.truth = hyperbolic(0.7, 0.02, 1.0);
  pressure.other_truths.push_back(hyperbolic(0.49, 0.02, 1.0));
  for (unsigned int s = 0; s < 20; ++s)
    {
      plain_first += gap::run_twin(both, candidates, plain_twin(0.7, true), fit,
                                   n, bands, held_out(), 100 + s)
                       .found == "plain";
      pressure_first += gap::run_twin(both, candidates, pressure, fit, n, bands,
                                      held_out(), 200 + s)
                          .found == "pressure";
    }
  EXPECT_GE(plain_first, 19u);
  EXPECT_GE(pressure_first, 19u);
}

TEST(GapConditions, AConditionWithAWideFloorTellsLittle)
{
  // the second condition's own floors 1000 times wider: its residuals
  // weigh 1e-6 of the first's, and the two effects are nearly tied again
  // (with the first condition's floors at both, delta 28.3: the test above)
  const coupling::StrainBands bands;
  const auto n = noise(0.03, 0.3), wide = noise(30.0, 300.0);
  const auto c1 = condition(1.0), c2 = condition(2.0);
  const std::vector<const gap::ResponseLibrary *> both{&c1, &c2};
  const gap::FitNoise fit{n, n, false}, wide_fit{wide, wide, false};
  const auto own =
    gap::identifiability(both, candidates, plain_twin(0.7, true), fit, n, bands,
                         held_out(), {&fit, &wide_fit});
  const double l = std::log(0.7) / 0.03;
  ASSERT_EQ(own.nearest().effect, "pressure");
  // "pressure" stays at the first condition's v = 0.7 and misses the
  // second's level by ln 0.7 in units of 30: (L / 30)^2 = 1.4e-4
  EXPECT_NEAR(own.nearest().delta, l * l * 1e-6, 1e-5);
  // detection is against the noise drawn, the same at both
  EXPECT_NEAR(own.chi2_baseline, 2.0 * l * l, 1e-6);
  try
    {
      gap::run_twin(both, candidates, plain_twin(0.7, true), fit, n, bands,
                    held_out(), 1, {&fit});
      FAIL() << "no error for one floor on two conditions";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("1 floors for 2 conditions"),
                std::string::npos)
        << e.what();
    }
}

TEST(GapConditions, EveryConditionNeedsItsTruth)
{
  const coupling::StrainBands bands;
  const auto n = noise(0.03, 0.3);
  const auto c1 = condition(1.0), c2 = condition(2.0);
  const std::vector<const gap::ResponseLibrary *> both{&c1, &c2};
  try
    {
      gap::run_twin(both, candidates, plain_twin(0.7, false),
                    gap::FitNoise{n, n, false}, n, bands, held_out(), 1);
      FAIL() << "no error for one truth on two conditions";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("1 truths for 2 conditions"),
                std::string::npos)
        << e.what();
    }
}
