// The gap metric, the attribution and the twin machinery on an analytic
// model with known answers: hyperbolic curves whose G0, reference strain
// and damping floor are the "effects".
#include "analytic_gap_library.h"
#include "common/errors.h"
#include "coupling/gap/attribution.h"
#include "coupling/gap/twins.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;

using namespace analytic_gap;

TEST(GapMetric, ChiSquareQuantileMatchesTables)
{
  // 95 % quantiles as tabulated to three decimals (Abramowitz and Stegun,
  // table 26.8; NIST/SEMATECH e-Handbook 1.3.6.7.4): 3.841 (1),
  // 18.307 (10), 43.773 (30); half a unit of the last digit
  EXPECT_NEAR(gap::chi2_quantile_95(1), 3.841, 5e-4);
  EXPECT_NEAR(gap::chi2_quantile_95(10), 18.307, 5e-4);
  EXPECT_NEAR(gap::chi2_quantile_95(30), 43.773, 5e-4);
  // 1 dof: the square of the normal's 97.5 % point, 1.959963984540054
  EXPECT_NEAR(gap::chi2_quantile_95(1), std::pow(1.959963984540054, 2), 1e-12);
}

TEST(GapMetric, ResidualsNormalisedByTheBandNoise)
{
  const coupling::StrainBands bands;
  const auto m = hyperbolic(1.0, 0.02, 1.0);
  auto t = target(m);
  EXPECT_NEAR(gap::gap_between(m, t, noise(0.05, 0.5), bands).chi2, 0.0, 1e-20);
  for (auto &g : t.modulus)
    g *= std::exp(-0.1); // model 10 % (in ln) above the target: level only
  auto gap = gap::gap_between(m, t, noise(0.05, 0.5), bands);
  EXPECT_EQ(gap.n, 12u); // Gmax, 5 shape points, 6 damping points
  EXPECT_NEAR(gap.chi2, 4.0, 1e-9);
  EXPECT_NEAR(gap.terms[0].mean_residual, 0.1, 1e-12);
  EXPECT_FALSE(gap.significant());
  // a shape change at the largest strain only
  t = target(m);
  t.modulus.back() *= std::exp(-0.2);
  gap = gap::gap_between(m, t, noise(0.05, 0.5), bands);
  EXPECT_NEAR(gap.chi2, 16.0, 1e-9);
  EXPECT_NEAR(gap.band_chi2("large"), 16.0, 1e-9);
  EXPECT_NEAR(gap.terms[0].chi2, 0.0, 1e-20);
  // a target point beyond the model's strains does not count
  t.gamma_percent.push_back(1.0);
  t.modulus.push_back(1e6);
  t.damping_percent.push_back(30);
  EXPECT_EQ(gap::gap_between(m, t, noise(0.05, 0.5), bands).n, 12u);
}

TEST(GapAttribution, FindsThePlantedEffectAndItsValue)
{
  const coupling::StrainBands bands;
  const auto lib = library();
  const auto truth = target(hyperbolic(1.0, 0.02, 3.3));
  const auto d = gap::diagnose(lib, names, {truth}, noise(0.03, 0.3), bands);
  EXPECT_TRUE(d.before.significant());
  EXPECT_EQ(d.found(), "damping floor");
  EXPECT_NEAR(d.ranking.front().value, 3.3, 0.02);
  EXPECT_LE(d.ranking.front().low, 3.3);
  EXPECT_GE(d.ranking.front().high, 3.3);
  EXPECT_NEAR(d.ranking.front().explained("large"), 1.0, 1e-3);
  ASSERT_EQ(d.greedy.size(), 1u); // nothing left to add
  EXPECT_EQ(d.attributed.count("damping floor"), 1u);
}

TEST(GapAttribution, GreedyAddsASecondEffectWhenTwoArePlanted)
{
  const coupling::StrainBands bands;
  const auto truth = target(hyperbolic(0.8, 0.02, 3.0));
  const auto d =
    gap::diagnose(library(), names, {truth}, noise(0.03, 0.3), bands);
  ASSERT_EQ(d.greedy.size(), 2u);
  EXPECT_NEAR(d.attributed.at("stiffness"), 0.8, 0.01);
  EXPECT_NEAR(d.attributed.at("damping floor"), 3.0, 0.02);
  EXPECT_FALSE(d.greedy.back().after.significant());
}

TEST(GapAttribution, NullTargetHasNoSignificantGap)
{
  const coupling::StrainBands bands;
  gap::TwinCase null;
  null.truth = hyperbolic(1.0, 0.02, 1.0);
  const auto o = gap::run_twin(library(), names, null, noise(0.03, 0.3), bands,
                               {false, true, false, true, false, false}, 7);
  EXPECT_EQ(o.found, "none");
  EXPECT_FALSE(o.detectable);
}

TEST(GapTwins, PlantedEffectsAreFoundAndRecoveredOnHeldOutStrains)
{
  const coupling::StrainBands bands;
  const auto n = noise(0.03, 0.3);
  std::vector<gap::TwinOutcome> out;
  const std::vector<bool> held{false, true, false, true, false, false};
  const std::vector<std::pair<std::string, gap::ModelCurve>> plants{
    {"stiffness", hyperbolic(0.7, 0.02, 1.0)},
    {"reference strain", hyperbolic(1.0, 0.035, 1.0)},
    {"damping floor", hyperbolic(1.0, 0.02, 3.5)},
    {"none", hyperbolic(1.0, 0.02, 1.0)}};
  unsigned int seed = 1;
  for (const auto &[name, curve] : plants)
    {
      gap::TwinCase t;
      t.planted = name;
      t.truth = curve;
      out.push_back(gap::run_twin(library(), names, t, n, bands, held, seed++));
    }
  for (std::size_t k = 0; k + 1 < out.size(); ++k)
    {
      EXPECT_EQ(out[k].found, out[k].planted);
      EXPECT_GT(out[k].recovered, 0.7) << out[k].planted;
    }
  const auto m = gap::confusion_matrix(names, out);
  EXPECT_EQ(m.n_twins, 3u);
  EXPECT_EQ(m.n_correct, 3u);
  EXPECT_TRUE(m.null_clean);
  EXPECT_EQ(m.n_null, 1u);
  EXPECT_EQ(m.n_null_gap, 0u);
  EXPECT_EQ(m.counts[2][2], 1u);
  EXPECT_EQ(m.counts[3][3], 1u);
}

// the null twins' false alarms are counted, not only flagged: three null
// draws of which one named an effect, and one effect twin that missed
TEST(GapTwins, ConfusionMatrixCountsNullFalseAlarms)
{
  std::vector<gap::TwinOutcome> out(4);
  out[0].planted = out[1].planted = out[2].planted = "none";
  out[0].found = out[2].found = "none";
  out[1].found = "rolling resistance";
  out[3].planted = "rolling resistance";
  out[3].found = "none";
  const auto m =
    gap::confusion_matrix({"rolling resistance", "loading rate"}, out);
  EXPECT_EQ(m.n_null, 3u);
  EXPECT_EQ(m.n_null_gap, 1u);
  EXPECT_FALSE(m.null_clean);
  EXPECT_EQ(m.n_twins, 1u);
  EXPECT_EQ(m.n_correct, 0u);
  EXPECT_EQ(m.counts[2][0], 1u); // a null draw named rolling resistance
  EXPECT_EQ(m.counts[2][2], 2u);
  EXPECT_EQ(m.counts[0][2], 1u); // the effect twin answered none
}

// the planted value of a twin, by hand: an effect whose baseline is its
// range's low end (rolling resistance 0 in [0, 0.1]) is planted alike by
// both rules; one whose baseline is the high end (contact stiffness 1 in
// [0.25, 1]) or the middle (strain radius 0.8 in [0.6, 1]) is moved by
// the same share of its span only when counted from the baseline
TEST(GapTwins, PlantedValueIsAShareOfTheSpanFromTheBaseline)
{
  using gap::PlantedFrom;
  gap::EffectSpec rolling, stiffness, radius, outside;
  rolling.baseline = 0.0, rolling.low = 0.0, rolling.high = 0.1;
  stiffness.baseline = 1.0, stiffness.low = 0.25, stiffness.high = 1.0;
  radius.baseline = 0.8, radius.low = 0.6, radius.high = 1.0;
  outside.baseline = 0.1, outside.low = 0.2, outside.high = 0.95;
  const auto from_b = PlantedFrom::baseline, from_low = PlantedFrom::range_low;
  EXPECT_NEAR(gap::planted_value(rolling, 0.63, from_b), 0.063, 1e-15);
  EXPECT_NEAR(gap::planted_value(rolling, 0.63, from_low), 0.063, 1e-15);
  EXPECT_NEAR(gap::planted_value(stiffness, 0.63, from_b), 0.5275, 1e-15);
  EXPECT_NEAR(gap::planted_value(stiffness, 0.63, from_low), 0.7225, 1e-15);
  // a tie goes to the high end
  EXPECT_NEAR(gap::planted_value(radius, 0.63, from_b), 0.926, 1e-15);
  EXPECT_NEAR(gap::planted_value(radius, 0.63, from_low), 0.852, 1e-15);
  // a baseline outside the range: never planted outside it
  EXPECT_NEAR(gap::planted_value(outside, 0.05, from_b), 0.2, 1e-15);
  EXPECT_NEAR(gap::planted_value(outside, 1.0, from_b), 0.95, 1e-15);
  EXPECT_EQ(from_keyword(gap::planted_from_keywords, "range low",
                         "gap diagnosis/twin planted from"),
            from_low);
  EXPECT_THROW(from_keyword(gap::planted_from_keywords, "middle",
                            "gap diagnosis/twin planted from"),
               InputError);
}

TEST(GapAttribution, DroppedPointIsBracketedByItsNeighbours)
{
  // the quality gate dropped the stiffness 0.75 run's smallest amplitude:
  // the emulator there interpolates between 0.625 and 0.875 (ln G linear in
  // the value), elsewhere it still uses the 0.75 run itself
  auto l = library();
  auto &r = l.effects[0];
  ASSERT_NEAR(r.values[2], 0.75, 1e-12);
  r.curves[2].modulus[0] = NAN;
  r.curves[2].damping_percent[0] = NAN;
  const auto e = gap::emulate(l, {{"stiffness", 0.75}});
  const double g_lo = 100e6 * 0.625 / (1.0 + 1e-4 / 0.02),
               g_hi = 100e6 * 0.875 / (1.0 + 1e-4 / 0.02);
  EXPECT_NEAR(e.modulus[0], std::sqrt(g_lo * g_hi), 1e-6 * g_lo);
  EXPECT_TRUE(std::isfinite(e.damping_percent[0]));
  EXPECT_NEAR(e.modulus[1], 100e6 * 0.75 / (1.0 + 4e-4 / 0.02), 1e-3);
  // at a computed value the dropped point does not come back
  const auto lo = gap::emulate(l, {{"stiffness", 0.625}});
  EXPECT_NEAR(lo.modulus[0], g_lo, 1e-6 * g_lo);
  // every value dropped at an amplitude: that amplitude is NaN, not zero
  for (auto &c : r.curves)
    c.modulus[0] = NAN;
  EXPECT_TRUE(std::isnan(gap::emulate(l, {{"stiffness", 0.7}}).modulus[0]));
}
