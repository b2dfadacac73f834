// Identifiability of planted effects: the noncentral chi2 against closed
// forms and sampling, and the noise-free separation of effects against the
// twins' own answers under noise on the analytic model.
#include "analytic_gap_library.h"
#include "coupling/gap/identifiability.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace torshear;
using namespace analytic_gap;

namespace
{
  double normal_cdf(const double x)
  {
    return 0.5 * std::erfc(-x / std::sqrt(2.0));
  }

  // the stiffness effect with a small change of the reference strain tied
  // to it: the same G0, a slightly different shape
  gap::EffectResponse tied_rival(const double coupling_strength)
  {
    gap::EffectResponse r;
    r.spec.name = "tied";
    r.spec.baseline = 1.0;
    r.spec.low = 0.5;
    r.spec.high = 1.0;
    for (int k = 0; k <= 20; ++k)
      {
        const double v = 0.5 + 0.5 * k / 20.0;
        r.values.push_back(v);
        r.curves.push_back(
          hyperbolic(v, 0.02 * (1.0 + coupling_strength * (1.0 - v)), 1.0));
      }
    return r;
  }
  // stiffness planted at v on the analytic model: only G0 moves
  gap::TwinCase stiffness_twin(const double v)
  {
    gap::TwinCase t;
    t.planted = "stiffness";
    t.value = v;
    t.truth = hyperbolic(v, 0.02, 1.0);
    return t;
  }

  // the second and fourth of the six amplitudes held out
  std::vector<bool> held_out()
  {
    return {false, true, false, true, false, false};
  }

  // over `draws` twins from seed0 (amplitudes held out as held_out()): the
  // significant fits of `effect` ("" for any), and how often the planted
  // effect was named first
  struct TwinTally
  {
    unsigned int passed = 0, first = 0;
  };
  TwinTally tally(const gap::ResponseLibrary &lib, const gap::TwinCase &t,
                  const gap::FitNoise &noise, const gap::GapNoise &drawn,
                  const std::string &effect, const unsigned int seed0,
                  const unsigned int draws)
  {
    const coupling::StrainBands bands;
    TwinTally n;
    for (unsigned int s = 0; s < draws; ++s)
      {
        const auto o = gap::run_twin(lib, names, t, noise, drawn, bands,
                                     held_out(), seed0 + s);
        for (const auto &f : o.diagnosis.ranking)
          n.passed += f.significant && (effect.empty() || f.effect == effect);
        n.first += o.found == t.planted;
      }
    return n;
  }
} // namespace

TEST(NoncentralChi2, CentralCaseIsTheQuantile)
{
  for (const unsigned int k : {1u, 10u, 30u})
    EXPECT_NEAR(gap::noncentral_chi2_sf(k, 0.0, gap::chi2_quantile_95(k)), 0.05,
                1e-6);
}

TEST(NoncentralChi2, OneDofMatchesTheShiftedNormal)
{
  // (Z + sqrt(lambda))^2 > x  <=>  Z > sqrt(x) - sqrt(lambda) or Z < -sqrt(x) - sqrt(lambda)
  for (const double lambda : {0.5, 4.0, 9.0, 25.0, 200.0})
    {
      const double x = 3.841458820694124;
      const double exact = normal_cdf(std::sqrt(lambda) - std::sqrt(x)) +
                           normal_cdf(-std::sqrt(lambda) - std::sqrt(x));
      EXPECT_NEAR(gap::noncentral_chi2_sf(1.0, lambda, x), exact, 1e-9)
        << "lambda " << lambda;
    }
}

TEST(NoncentralChi2, TwelveDofMatchesSampling)
{
  // lambda spread over the dof as a mean shift; 200000 draws: SE < 0.0012
  std::mt19937_64 rng(7);
  std::normal_distribution<double> z(0.0, 1.0);
  const unsigned int k = 12;
  const double lambda = 20.0, x = gap::chi2_quantile_95(k);
  const double shift = std::sqrt(lambda / k);
  unsigned int above = 0;
  const unsigned int draws = 200000;
  for (unsigned int d = 0; d < draws; ++d)
    {
      double s = 0.0;
      for (unsigned int i = 0; i < k; ++i)
        s += std::pow(z(rng) + shift, 2);
      above += s > x;
    }
  EXPECT_NEAR(gap::noncentral_chi2_sf(k, lambda, x),
              static_cast<double>(above) / draws, 0.005);
}

TEST(GapIdentifiability, SeparableEffectAndNullCase)
{
  const coupling::StrainBands bands;
  const auto n = noise(0.03, 0.3);
  const std::vector<bool> held = held_out();
  gap::TwinCase stiff = stiffness_twin(0.7);
  const auto id = gap::identifiability(library(), names, stiff, n, bands, held);
  // only the level moves: chi2 = (ln 0.7 / 0.03)^2 in the Gmax term
  EXPECT_NEAR(id.chi2_baseline, std::pow(std::log(0.7) / 0.03, 2), 1e-6);
  EXPECT_EQ(id.n, 8u); // Gmax, 3 shape and 4 damping points not held out
  EXPECT_GT(id.p_detect, 0.999);
  EXPECT_LT(id.chi2_self, 1e-3); // 0.7 is off the grid: interpolation only
  ASSERT_EQ(id.rivals.size(), 2u);
  EXPECT_GT(id.nearest().delta, 100.0); // neither rival moves G0
  EXPECT_GT(id.nearest().p_beaten, 0.999);

  gap::TwinCase null;
  null.truth = library().baseline;
  const auto idn = gap::identifiability(library(), names, null, n, bands, held);
  EXPECT_NEAR(idn.chi2_baseline, 0.0, 1e-20);
  EXPECT_NEAR(idn.p_detect, 0.05, 1e-6); // the false-alarm rate
  EXPECT_TRUE(idn.rivals.empty());

  // a change far below the floor is detected hardly more often than nothing
  stiff.value = 0.99;
  stiff.truth = hyperbolic(0.99, 0.02, 1.0);
  const auto weak =
    gap::identifiability(library(), names, stiff, n, bands, held);
  EXPECT_LT(weak.p_detect, 0.08);
}

TEST(GapIdentifiability, IndistinguishableRivalsScoreAHalf)
{
  // a copy of the planted effect under another name cannot be told apart
  auto lib = library();
  auto copy = lib.effect("stiffness");
  copy.spec.name = "stiffness copy";
  lib.effects.push_back(copy);
  const std::vector<std::string> cands{"stiffness", "reference strain",
                                       "damping floor", "stiffness copy"};
  gap::TwinCase t;
  t.planted = "stiffness";
  t.value = 0.7;
  t.truth = hyperbolic(0.7, 0.02, 1.0);
  const auto id = gap::identifiability(lib, cands, t, noise(0.03, 0.3),
                                       coupling::StrainBands(), {});
  EXPECT_EQ(id.nearest().effect, "stiffness copy");
  EXPECT_NEAR(id.nearest().delta, 0.0, 1e-12);
  EXPECT_NEAR(id.nearest().p_beaten, 0.5, 1e-12);

  // a truth the planted effect cannot reach but a rival can: negative delta,
  // the planted effect loses the pair
  t.planted = "damping floor";
  t.value = 3.0;
  const auto lost = gap::identifiability(lib, cands, t, noise(0.03, 0.3),
                                         coupling::StrainBands(), {});
  EXPECT_LT(lost.nearest().delta, -100.0);
  EXPECT_LT(lost.nearest().p_beaten, 1e-6);
}

TEST(GapIdentifiability, PredictedPairRateMatchesTwinsUnderNoise)
{
  // planted stiffness against a rival with the same G0 and a slightly
  // different shape, at three strengths of the difference: the predicted
  // rate at which the twins rank the planted effect first against 600
  // twins with noise each (SE about 0.015; the prediction is first order
  // in the noise, tolerance 0.06, 3 SE; measured: 440, 541, 585 of 600
  // against 0.726, 0.887, 0.968 predicted at delta chi2 1.4, 5.9, 13.7)
  const coupling::StrainBands bands;
  const auto n = noise(0.03, 0.3);
  gap::TwinCase t;
  t.planted = "stiffness";
  t.value = 0.7;
  t.truth = hyperbolic(0.7, 0.02, 1.0);
  const std::vector<std::string> cands{"stiffness", "tied"};
  for (const double strength : {0.12, 0.25, 0.4})
    {
      auto lib = library();
      lib.effects.push_back(tied_rival(strength));
      const auto id = gap::identifiability(lib, cands, t, n, bands, {});
      ASSERT_EQ(id.rivals.size(), 1u);
      const double delta = id.nearest().delta;
      EXPECT_GT(delta, 0.5);
      EXPECT_LT(delta, 20.0); // informative: neither certain nor a coin toss
      unsigned int first = 0;
      const unsigned int draws = 600;
      for (unsigned int s = 0; s < draws; ++s)
        first += gap::run_twin(lib, cands, t, n, bands, {}, 100 + s).found ==
                 "stiffness";
      EXPECT_NEAR(static_cast<double>(first) / draws,
                  id.p_detect * id.nearest().p_beaten, 0.06)
        << "delta chi2 " << delta << ", twins " << first << " of " << draws;
    }
}

TEST(GapIdentifiability, NoiseDrawnBelowTheFloorScoresDetectionAgainstIt)
{
  // noise drawn at k times the floor on every residual: the baseline's gap
  // is scored against the drawn noise, so its noncentrality is the floor's
  // divided by k^2 and P(detect) the noncentral chi2's at the threshold;
  // the rivals are fitted against the floor, their pair noise scaled by k
  const coupling::StrainBands bands;
  const double k = 0.6;
  const auto n = noise(0.03, 0.3), drawn = noise(k * 0.03, k * 0.3);
  const std::vector<bool> held = held_out();
  gap::TwinCase stiff = stiffness_twin(0.93);
  const auto id =
    gap::identifiability(library(), names, stiff, n, drawn, bands, held);
  const auto at_floor =
    gap::identifiability(library(), names, stiff, n, bands, held);
  EXPECT_NEAR(id.chi2_baseline, at_floor.chi2_baseline / (k * k),
              1e-9 * id.chi2_baseline);
  EXPECT_NEAR(id.p_detect,
              gap::noncentral_chi2_sf(id.n, id.chi2_baseline, id.threshold),
              1e-12);
  EXPECT_GT(id.p_detect, at_floor.p_detect + 0.2); // the lab alone hides less
  EXPECT_NEAR(id.noise_ratio, k, 1e-12);
  EXPECT_NEAR(at_floor.noise_ratio, 1.0, 1e-12);
  ASSERT_FALSE(id.rivals.empty());
  const double d = id.nearest().delta;
  EXPECT_NEAR(d, at_floor.nearest().delta, 1e-12); // fitted against the floor
  // the score difference's moments, summed residual by residual, against
  // the first-order closed form Phi(sqrt(delta) / (2 k)), which they meet
  // when the planted fit meets the truth (measured 0.97876 against 0.97809)
  EXPECT_NEAR(id.nearest().p_beaten,
              normal_cdf(std::copysign(0.5 * std::sqrt(std::abs(d)) / k, d)),
              0.003);

  // the twins under noise: the baseline's gap found significant as often as
  // P(detect) says (400 draws, SE <= 0.025; tolerance 3 SE), and the null
  // twin's false alarms at the threshold's 5 %
  // and the planted effect's own fit passing its 3.84 as often as p_fit
  // says (first order; tolerance 0.08). Measured: 343 of 400 detected
  // against 0.836, 319 of 400 fits significant against 0.756
  EXPECT_GT(id.p_fit, 0.3);
  EXPECT_LT(id.p_fit, 0.95);
  unsigned int detected = 0, fit_passed = 0;
  const unsigned int draws = 400;
  for (unsigned int s = 0; s < draws; ++s)
    {
      const auto o =
        gap::run_twin(library(), names, stiff, n, drawn, bands, held, 5000 + s);
      detected += o.diagnosis.gap_significant;
      for (const auto &f : o.diagnosis.ranking)
        fit_passed += f.effect == "stiffness" && f.significant;
    }
  EXPECT_NEAR(static_cast<double>(detected) / draws, id.p_detect, 0.075)
    << detected << " of " << draws << " detected, P(detect) " << id.p_detect;
  EXPECT_NEAR(static_cast<double>(fit_passed) / draws, id.p_fit, 0.08)
    << fit_passed << " of " << draws << " fits significant, p_fit " << id.p_fit;
  gap::TwinCase null;
  null.truth = library().baseline;
  EXPECT_NEAR(gap::identifiability(library(), names, null, n, drawn, bands,
                                   held)
                .p_detect,
              0.05, 1e-6);
}

TEST(GapIdentifiability, TwinsDrawnAtTheFloorAreTheOneNoiseOverload)
{
  // drawn at the floor, run_twin is the one-noise overload, draw for draw
  const coupling::StrainBands bands;
  const auto n = noise(0.03, 0.3);
  const std::vector<bool> held = held_out();
  gap::TwinCase stiff = stiffness_twin(0.9);
  for (unsigned int s = 0; s < 5; ++s)
    {
      const auto a = gap::run_twin(library(), names, stiff, n, bands, held, s);
      const auto b =
        gap::run_twin(library(), names, stiff, n, n, bands, held, s);
      EXPECT_EQ(a.found, b.found);
      EXPECT_EQ(a.found_value, b.found_value);
      EXPECT_EQ(a.diagnosis.gap_significant, a.diagnosis.before.significant());
    }
}

TEST(GapIdentifiability, ExactFitsDivideByTheDrawnNoiseAndRankByLikelihood)
{
  // the damping floor made a measurement-level effect: with by_level its
  // fit alone divides by the exact floor (the drawn noise), a fit with a
  // DEM-level effect in it by the emulated one, and every fit is scored by
  // chi2 + sum of ln sigma^2; without by_level it is the one-floor diagnosis
  auto lib = library();
  for (auto &e : lib.effects)
    if (e.spec.name == "damping floor")
      e.spec.level = gap::EffectLevel::measurement;
  const coupling::StrainBands bands;
  const double k = 0.6;
  const auto floor = noise(0.03, 0.3), drawn = noise(k * 0.03, k * 0.3);
  const gap::FitNoise by_level{floor, drawn, true}, one{floor, drawn, false};
  gap::TwinCase t;
  t.planted = "damping floor";
  t.value = 1.25;
  t.truth = hyperbolic(1.0, 0.02, 1.25);
  const auto truth = target(t.truth);

  const auto exact =
    gap::fit_effect(lib, {}, "damping floor", {truth}, by_level, bands);
  EXPECT_TRUE(exact.exact);
  ASSERT_FALSE(exact.after.sigmas.empty());
  for (std::size_t i = 0; i < exact.after.keys.size(); ++i)
    EXPECT_DOUBLE_EQ(exact.after.sigmas[i],
                     exact.after.keys[i] / 1000000 == 2 ? k * 0.3 : k * 0.03);
  EXPECT_NEAR(exact.score, exact.after.chi2 + exact.after.log_det, 1e-12);
  // a DEM-level effect, alone or under it, divides by the floor
  const auto dem =
    gap::fit_effect(lib, {}, "stiffness", {truth}, by_level, bands);
  EXPECT_FALSE(dem.exact);
  const auto under = gap::fit_effect(lib, {{"stiffness", 0.9}}, "damping floor",
                                     {truth}, by_level, bands);
  EXPECT_FALSE(under.exact);
  for (const double s : under.after.sigmas)
    EXPECT_TRUE(s == 0.03 || s == 0.3);
  // the same fit against the drawn noise gains 1/k^2 as much chi2
  const auto plain =
    gap::fit_effect(lib, {}, "damping floor", {truth}, one, bands);
  EXPECT_FALSE(plain.exact);
  EXPECT_NEAR(exact.delta_chi2, plain.delta_chi2 / (k * k),
              1e-9 * exact.delta_chi2);
  EXPECT_EQ(plain.score, plain.after.chi2);

  // the planted effect's fit passes its test as often as p_fit says (300
  // twins, SE <= 0.03; tolerance 0.08, first order), and it is named first
  // at least as often as the product of the three probabilities (taken as
  // independent; detection and the fit's gain grow with the same noise, so
  // the product is low) and at most as often as the rarer of detection and
  // the fit's test, which naming needs both of. Measured: 241 of 300 fits
  // significant against p_fit 0.757; named 122 of 300 against the product
  // 0.332
  const std::vector<bool> held = held_out();
  const auto id =
    gap::identifiability(lib, names, t, by_level, drawn, bands, held);
  EXPECT_TRUE(id.exact);
  EXPECT_GT(id.p_fit, 0.2);
  EXPECT_LT(id.p_fit, 0.95);
  const unsigned int draws = 300;
  const auto n = tally(lib, t, by_level, drawn, "damping floor", 7000, draws);
  const unsigned int fit_passed = n.passed, first = n.first;
  const double predicted = id.p_detect * id.p_fit * id.nearest().p_beaten;
  EXPECT_NEAR(static_cast<double>(fit_passed) / draws, id.p_fit, 0.08)
    << fit_passed << " of " << draws << ", p_fit " << id.p_fit;
  EXPECT_GT(static_cast<double>(first) / draws, predicted - 0.05)
    << first << " of " << draws << " first, predicted " << predicted;
  EXPECT_LT(static_cast<double>(first) / draws,
            std::min(id.p_detect, id.p_fit) + 0.05)
    << first << " of " << draws << " first, P(detect) " << id.p_detect;
}

TEST(GapIdentifiability,
     AnEmulatedFitIsTestedByItsLikelihoodRatioAgainstTheExactBaseline)
{
  // by level, the baseline is a computed run (exact: the drawn noise) and
  // a DEM-level fit divides by the floor; its gain is -2 ln L of the
  // baseline minus its own, the score the ranking uses, so the wider
  // floor's ln sigma^2 counts against the fit
  const auto lib = library();
  const coupling::StrainBands bands;
  const double k = 0.5;
  const auto floor = noise(0.03, 0.3), drawn = noise(k * 0.03, k * 0.3);
  const gap::FitNoise by_level{floor, drawn, true};
  gap::TwinCase t;
  t.planted = "damping floor";
  t.value = 1.3;
  t.truth = hyperbolic(1.0, 0.02, 1.3);
  const auto f = gap::fit_effect(lib, {}, "damping floor", {target(t.truth)},
                                 by_level, bands);
  EXPECT_FALSE(f.exact);
  ASSERT_EQ(f.start.n, f.after.n);
  double start = 0.0, after = 0.0;
  for (std::size_t i = 0; i < f.start.n; ++i)
    {
      const bool d = f.start.keys[i] / 1000000 % 100 == 2;
      EXPECT_DOUBLE_EQ(f.start.sigmas[i], d ? k * 0.3 : k * 0.03);
      EXPECT_DOUBLE_EQ(f.after.sigmas[i], d ? 0.3 : 0.03);
      start += std::pow(f.start.residuals[i] / f.start.sigmas[i], 2) +
               std::log(f.start.sigmas[i] * f.start.sigmas[i]);
      after += std::pow(f.after.residuals[i] / f.after.sigmas[i], 2) +
               std::log(f.after.sigmas[i] * f.after.sigmas[i]);
    }
  EXPECT_NEAR(f.delta_chi2, start - after, 1e-9 * std::abs(start - after));
  // the same baseline residuals: 1/k^2 the chi2 on the fit's floor, and
  // the gain is the chi2 gain on that floor plus what the exact floor adds
  // to the baseline's chi2, less the 12 residuals' ln(1/k^2)
  EXPECT_NEAR(f.start.chi2, f.before.chi2 / (k * k), 1e-9 * f.start.chi2);
  EXPECT_NEAR(f.delta_chi2,
              f.before.chi2 - f.after.chi2 + (f.start.chi2 - f.before.chi2) -
                12.0 * std::log(1.0 / (k * k)),
              1e-9 * f.start.chi2);

  // on noisy truths the test passes as often as p_fit (the exact moments
  // with both floors) says: 300 twins, SE <= 0.03, tolerance 0.08; with
  // no effect planted a DEM-level fit is significant less often than the
  // 5 % of a chi2 test on one floor (the wider floor's ln sigma^2
  // outweighs what it absorbs): the bound is 0.05 on 900 fits (SE 0.007).
  // Measured: 239 of 300 against p_fit 0.796; 12 of 900 null fits
  const std::vector<bool> held = held_out();
  const auto id =
    gap::identifiability(lib, names, t, by_level, drawn, bands, held);
  EXPECT_GT(id.p_fit, 0.2);
  EXPECT_LT(id.p_fit, 0.95);
  gap::TwinCase null;
  null.truth = lib.baseline;
  const unsigned int draws = 300;
  const unsigned int passed =
    tally(lib, t, by_level, drawn, "damping floor", 9000, draws).passed;
  const unsigned int null_passed =
    tally(lib, null, by_level, drawn, "", 9000, draws).passed;
  EXPECT_NEAR(static_cast<double>(passed) / draws, id.p_fit, 0.08)
    << passed << " of " << draws << ", p_fit " << id.p_fit;
  EXPECT_LT(static_cast<double>(null_passed) / (3.0 * draws), 0.05)
    << null_passed << " of " << 3 * draws << " null fits significant";
}

TEST(GapMetric, ResidualKeysPairTheSamePointsOfTwoModels)
{
  // every counted residual carries its SD and a key; chi2 and -2 ln L can
  // be taken over the keys two gaps share
  const coupling::StrainBands bands;
  const auto n = noise(0.03, 0.3);
  const auto t = target(hyperbolic(0.9, 0.02, 1.2));
  auto a = gap::gap_between(hyperbolic(1.0, 0.02, 1.0), t, n, bands);
  auto b = gap::gap_between(hyperbolic(1.0, 0.03, 1.0), t, n, bands);
  ASSERT_EQ(a.residuals.size(), a.n);
  EXPECT_EQ(a.n, 12u); // Gmax, 5 shape and 6 damping points
  double chi2 = 0.0, log_det = 0.0;
  for (std::size_t i = 0; i < a.n; ++i)
    {
      chi2 += std::pow(a.residuals[i] / a.sigmas[i], 2);
      log_det += std::log(a.sigmas[i] * a.sigmas[i]);
    }
  EXPECT_NEAR(chi2, a.chi2, 1e-9 * a.chi2);
  EXPECT_NEAR(log_det, a.log_det, 1e-12 * std::abs(log_det));
  // the same points: the shared keys are all of them
  const auto all = gap::common_keys({&a, &b});
  EXPECT_EQ(all.size(), a.n);
  EXPECT_NEAR(a.chi2_on(all), a.chi2, 1e-9 * a.chi2);
  // b without its largest strain: the shared keys lose that point's shape
  // and damping residuals, and chi2 over them drops by exactly their terms
  auto short_t = t;
  short_t.use.assign(t.gamma_percent.size(), true);
  short_t.use.back() = false;
  const auto c =
    gap::gap_between(hyperbolic(1.0, 0.03, 1.0), short_t, n, bands);
  const auto shared = gap::common_keys({&a, &c});
  EXPECT_EQ(shared.size(), a.n - 2);
  // residuals run Gmax, then point by point its shape (not at the first)
  // and its damping
  const double last_shape = a.residuals[a.n - 2] / a.sigmas[a.n - 2],
               last_damping = a.residuals.back() / a.sigmas.back();
  EXPECT_NEAR(a.chi2_on(shared),
              a.chi2 - last_shape * last_shape - last_damping * last_damping,
              1e-9 * a.chi2);
  // two targets: the second target's keys do not meet the first's
  gap::Gap two = a;
  two.add(a);
  EXPECT_EQ(gap::common_keys({&two, &a}).size(), a.n);
  EXPECT_EQ(two.keys.size(), 2 * a.n);
}
