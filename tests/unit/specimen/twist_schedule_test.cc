#include "dem/motion_group.h"
#include "dem/specimen/torsion_test.h"
#include "dem/specimen/torsion_test_parameters.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear::dem;

namespace
{
  // the G1 main job's specimen: H = 0.1 m, R = 25 mm, 1518 kg/m^3
  std::vector<TwistSegment> schedule(const unsigned int conditioning)
  {
    TorsionTestParameters t;
    t.amplitudes_percent = {1e-4, 1e-2};
    t.cycles = 2;
    t.settle_time = 0.015;
    t.period_factor = 15.0;
    t.conditioning_cycles = conditioning;
    return twist_schedule(t, 0.1, 0.025, 1518.0, 3.7e-3, 1e5);
  }
} // namespace

// Without conditioning the segments are back to back from the settle time,
// each `cycles` periods long; the period is 15 transit times of the guess
// G = G0 / (1 + gamma / gamma_r): H / sqrt(G / rho) = 0.1 / sqrt(149.7e6 /
// 1518) = 3.184e-4 s at 1e-4 %.
TEST(TwistSchedule, SegmentsBackToBackFromTheSettleTime)
{
  const auto s = schedule(0);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].transit_time, 0.1 / std::sqrt(150e6 / 1.002 / 1518.0),
              1e-12);
  EXPECT_DOUBLE_EQ(s[0].period, 15.0 * s[0].transit_time);
  EXPECT_DOUBLE_EQ(s[0].drive_start, 0.015);
  EXPECT_DOUBLE_EQ(s[0].t_start, 0.015);
  EXPECT_DOUBLE_EQ(s[1].t_start, 0.015 + 2.0 * s[0].period);
  EXPECT_DOUBLE_EQ(s[1].drive_start, s[1].t_start);
  // gamma = theta r / H at r = 0.8 R
  EXPECT_NEAR(s[0].theta0 * 0.8 * 0.025 / 0.1, 1e-6, 1e-18);
}

// Conditioning cycles: the drive at the first amplitude begins at the
// settle time, its analysed cycles whole periods later, the later
// segments shift by as much; the angle of the cap runs on through the
// start of the first analysed cycle without a jump, and is zero before.
TEST(TwistSchedule, ConditioningCyclesPrecedeTheFirstAnalysedCycle)
{
  const auto plain = schedule(0);
  const auto s = schedule(3);
  const double p = s[0].period;
  EXPECT_DOUBLE_EQ(p, plain[0].period);
  EXPECT_DOUBLE_EQ(s[0].drive_start, 0.015);
  EXPECT_NEAR(s[0].t_start, 0.015 + 3.0 * p, 1e-15);
  EXPECT_NEAR(s[1].t_start, plain[1].t_start + 3.0 * p, 1e-15);
  EXPECT_DOUBLE_EQ(s[1].drive_start, s[1].t_start);

  MotionGroup g;
  g.schedule = motion_schedule(s);
  ASSERT_EQ(g.schedule.size(), 2u);
  const double a = s[0].theta0;
  EXPECT_EQ(g.angle(0.015 - 1e-9), 0.0);
  EXPECT_NEAR(g.angle(0.015 + 0.25 * p), a, 1e-12 * a);
  EXPECT_NEAR(g.angle(s[0].t_start + 0.25 * p), a, 1e-9 * a);
  const double eps = 1e-4 * p;
  EXPECT_NEAR(g.angle(s[0].t_start - eps),
              g.angle(s[0].t_start + eps) -
                2.0 * a * std::sin(2.0 * M_PI * 1e-4),
              1e-9 * a);
  EXPECT_NEAR(g.angle_rate(s[0].t_start - eps),
              g.angle_rate(s[0].t_start + eps), 1e-6 * a * 2.0 * M_PI / p);
}
