// The leave-one-out emulation error on the analytic library, against hand
// calculations: a response linear in its value is emulated exactly; a G0
// scale a (G proportional to a, emulated with ln G linear in a between the
// neighbours of the dropped value) misses ln G0 by
// (ln a_{k-1} + ln a_{k+1}) / 2 - ln a_k and nothing else.
#include "analytic_gap_library.h"
#include "coupling/gap/emulation_error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;
using namespace analytic_gap;

TEST(GapEmulationError, LinearResponseIsEmulatedExactly)
{
  const coupling::StrainBands bands;
  auto lib = library();
  lib.effects.erase(lib.effects.begin(), lib.effects.begin() + 2);
  ASSERT_EQ(lib.effects.front().spec.name, "damping floor"); // D = c + ...
  const auto e = gap::emulation_error(lib, bands);
  EXPECT_EQ(e.left_out.size(), 3u); // the interior of five values
  EXPECT_NEAR(e.log_g0, 0.0, 1e-12);
  for (unsigned int b = 0; b < bands.n_bands(); ++b)
    {
      EXPECT_NEAR(e.shape[b], 0.0, 1e-12);
      EXPECT_NEAR(e.damping[b], 0.0, 1e-12);
    }
}

TEST(GapEmulationError, G0ScaleMissesByTheCurvatureOfItsLogarithm)
{
  const coupling::StrainBands bands;
  auto lib = library();
  lib.effects.resize(1);
  ASSERT_EQ(lib.effects.front().spec.name, "stiffness"); // 0.5 ... 1, 5 values
  const auto e = gap::emulation_error(lib, bands);
  ASSERT_EQ(e.left_out.size(), 3u);
  double ss = 0.0;
  for (const double a : {0.625, 0.75, 0.875})
    {
      const double r =
        0.5 * (std::log(a - 0.125) + std::log(a + 0.125)) - std::log(a);
      ss += r * r;
    }
  EXPECT_NEAR(e.log_g0, std::sqrt(ss / 3.0), 1e-12);
  EXPECT_GT(e.log_g0, 0.01); // the check can fail: about 0.016
  for (unsigned int b = 0; b < bands.n_bands(); ++b)
    {
      EXPECT_NEAR(e.shape[b], 0.0, 1e-12);
      EXPECT_NEAR(e.damping[b], 0.0, 1e-12);
    }
  // a measurement-level response is exact by construction: not counted
  lib.effects.front().spec.level = gap::EffectLevel::measurement;
  EXPECT_TRUE(gap::emulation_error(lib, bands).left_out.empty());
}

TEST(GapEmulationError, TwinFloorIsTheLabAndTheEmulationInQuadrature)
{
  gap::GapNoise floor;
  floor.lab_log_g0 = 0.24;
  floor.dem_log_g0 = 5.0; // the real data's model part: not used
  floor.lab_shape = {0.015, 0.02, 0.047};
  floor.lab_damping = {0.43, 0.32, 0.39};
  gap::EmulationError e;
  e.log_g0 = 0.07;
  e.shape = {0.0, 0.04, 0.0};
  e.damping = {0.0, 0.7, 1.5};
  const auto n = gap::twin_noise_floor(floor, e, 0.016, 0.5);
  EXPECT_NEAR(n.sd_log_g0, 0.25, 1e-12);    // 0.24, 0.07: 0.25
  EXPECT_NEAR(n.sd_shape[0], 0.016, 1e-15); // the minimum
  EXPECT_NEAR(n.sd_shape[1], std::hypot(0.02, 0.04), 1e-15);
  EXPECT_NEAR(n.sd_damping[0], 0.5, 1e-15); // the minimum
  EXPECT_NEAR(n.sd_damping[2], std::hypot(0.39, 1.5), 1e-15);
  EXPECT_NEAR(n.dem_damping[1], 0.7, 1e-15);
}

TEST(GapEmulationError, LabSpreadKeepsOnlyTheLabPart)
{
  // the noise drawn on a twin's truth: the lab's spreads, floored at the
  // minima, and no model part at all (not the real data's, not the twins')
  gap::GapNoise floor;
  floor.lab_log_g0 = 0.24;
  floor.dem_log_g0 = 0.05;
  floor.sd_log_g0 = std::hypot(0.24, 0.05);
  floor.lab_shape = {0.015, 0.02, 0.047};
  floor.dem_shape = {0.035, 0.04, 0.047};
  floor.lab_damping = {0.43, 0.05, 0.39};
  floor.dem_damping = {0.71, 0.73, 1.48};
  const auto n = gap::lab_spread(floor, 0.016, 0.1);
  EXPECT_NEAR(n.sd_log_g0, 0.24, 1e-15);
  EXPECT_NEAR(n.sd_shape[0], 0.016, 1e-15); // the minimum, not 0.015
  EXPECT_NEAR(n.sd_shape[2], 0.047, 1e-15);
  EXPECT_NEAR(n.sd_damping[0], 0.43, 1e-15);
  EXPECT_NEAR(n.sd_damping[1], 0.1, 1e-15); // the minimum
  EXPECT_EQ(n.dem_log_g0, 0.0);
  for (unsigned int b = 0; b < 3; ++b)
    {
      EXPECT_EQ(n.dem_shape[b], 0.0);
      EXPECT_EQ(n.dem_damping[b], 0.0);
    }
}

TEST(GapEmulationError, EmulatedFloorAddsTheErrorToTheModelPart)
{
  // what an emulated fit on the real data divides by: the floor with the
  // library's error in quadrature, in the model part and the total, the
  // lab part untouched (a 3-4-5 triangle in every term)
  gap::GapNoise floor;
  floor.lab_log_g0 = 0.2;
  floor.dem_log_g0 = 0.3;
  floor.sd_log_g0 = 0.3;
  floor.lab_shape = {0.1, 0.1};
  floor.dem_shape = {0.3, 0.6};
  floor.sd_shape = {0.3, 0.6};
  floor.lab_damping = {1.0, 1.0};
  floor.dem_damping = {3.0, 6.0};
  floor.sd_damping = {3.0, 6.0};
  gap::EmulationError e;
  e.log_g0 = 0.4;
  e.shape = {0.4, 0.8};
  e.damping = {4.0, 8.0};
  const auto n = gap::emulated_noise_floor(floor, e);
  EXPECT_NEAR(n.sd_log_g0, 0.5, 1e-15);
  EXPECT_NEAR(n.dem_log_g0, 0.5, 1e-15);
  EXPECT_EQ(n.lab_log_g0, 0.2);
  for (unsigned int b = 0; b < 2; ++b)
    {
      EXPECT_NEAR(n.sd_shape[b], 0.5 * (b + 1), 1e-15);
      EXPECT_NEAR(n.dem_shape[b], 0.5 * (b + 1), 1e-15);
      EXPECT_NEAR(n.sd_damping[b], 5.0 * (b + 1), 1e-14);
      EXPECT_EQ(n.lab_damping[b], 1.0);
    }
  // no error measured: the floor itself
  const auto same = gap::emulated_noise_floor(floor, gap::EmulationError{});
  EXPECT_EQ(same.sd_log_g0, floor.sd_log_g0);
  EXPECT_EQ(same.sd_shape, floor.sd_shape);
  EXPECT_EQ(same.sd_damping, floor.sd_damping);
}
