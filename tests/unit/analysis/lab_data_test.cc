#include "../../common/case_loader.h"
#include "coupling/analysis/curve_comparison.h"
#include "coupling/analysis/curves_report.h"
#include "coupling/analysis/lab_data.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;

namespace
{
  std::vector<coupling::LabRecord> lab()
  {
    return coupling::load_lab_tests(
      test_support::source_path("data/lab/lab_tests.csv"));
  }
} // namespace

TEST(LabData, LoadsEveryRowAndSelects)
{
  const auto all = lab();
  EXPECT_EQ(all.size(), 215u); // data rows of the shipped table
  coupling::LabSelection s;
  s.test_id = "TS1-100-01";
  s.frequency_hz = 0.1;
  const auto ts = coupling::select(all, s);
  ASSERT_EQ(ts.size(), 16u);
  EXPECT_DOUBLE_EQ(ts.front().gamma_percent, 0.00015);
  EXPECT_DOUBLE_EQ(ts.back().modulus_mpa, 53.92);
  coupling::LabSelection test_only;
  test_only.test_id = "TS1-100-01";
  EXPECT_EQ(coupling::split_curves(coupling::select(all, test_only)).size(),
            5u);
}

TEST(LabData, KnownInconsistenciesAreFlaggedNotFixed)
{
  const auto all = lab();
  bool point8 = false, no_g0 = false;
  for (const auto &r : all)
    {
      if (r.test_id == "RC1-100-01" && r.point == 8)
        {
          EXPECT_DOUBLE_EQ(r.modulus_ratio, 0.94429451); // kept as printed
          point8 = !r.flags.empty();
        }
      if (r.test_id == "RC1-100-02")
        no_g0 = no_g0 || (!r.flags.empty() &&
                          r.flags[0].find("G/G0 = 1") != std::string::npos);
    }
  EXPECT_TRUE(point8);
  EXPECT_TRUE(no_g0);
}

TEST(CurveComparison, LogStrainInterpolationAndZeroResidualForSameCurve)
{
  coupling::DegradationCurve c{"c", {1e-4, 1e-2}, {1.0, 0.5}, {1.0, 3.0}};
  double r, d;
  coupling::interpolate_log_strain(c, 1e-3, r, d); // halfway in log strain
  EXPECT_DOUBLE_EQ(r, 0.75);
  EXPECT_DOUBLE_EQ(d, 2.0);
  coupling::interpolate_log_strain(c, 1e-1, r, d);
  EXPECT_TRUE(std::isnan(r)); // no extrapolation
  const coupling::StrainBands bands;
  EXPECT_EQ(bands.band_of(5e-4), 0u);
  EXPECT_EQ(bands.band_of(5e-3), 1u);
  EXPECT_EQ(bands.band_of(5e-2), 2u);
  const auto res = coupling::compare_curves(c, c, bands, {});
  for (const auto &b : res)
    {
      if (b.n_points > 0)
        {
          EXPECT_EQ(b.rms_modulus_ratio, 0.0);
        }
    }
}

TEST(NoiseFloor, FrequencyAndReplicateSpreadArePositive)
{
  const coupling::StrainBands bands;
  const auto n =
    coupling::noise_floor(lab(), {"TS1-100-01", "TS1-100-02"}, bands);
  for (unsigned int b = 0; b < 3; ++b)
    {
      EXPECT_GT(n.frequency[b].n_points, 0u);
      EXPECT_GT(n.replicate[b].sd_modulus_ratio, 0.0);
      EXPECT_GE(n.combined[b].sd_damping, n.frequency[b].sd_damping);
    }
}
