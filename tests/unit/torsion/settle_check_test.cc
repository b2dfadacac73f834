// The report's creep check (coupling/torsion/settle_check.h) on synthetic
// strip records: a strip drifting linearly by a whole top twist per period
// does not bias the profile (its fit removes a linear drift) and passes; a
// strip moving in phase with the drive-to-be by 0.1 of the top twist is
// flagged with that ratio; a settle shorter than one period is not checked.
// (Before, the check flagged any change over the last period, and the main
// job's report called its specimen creeping at 2.7 top twists while its
// profile at 1e-4 % had R^2 0.992.)
#include "coupling/torsion/settle_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace torshear;
namespace fs = std::filesystem;

namespace
{
  const double period = 0.005, drive = 0.03, theta0 = 1e-5;

  /** strip_twist.csv with three strips: 0 still, 1 = f(t), 2 = f(t) / 2 */
  std::string record(const std::string &name,
                     const std::function<double(double)> &f)
  {
    const fs::path dir = fs::temp_directory_path() / ("settle_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream out(dir / "strip_twist.csv");
    out.precision(17);
    out << "# strips\ntime,twist_0,twist_1,twist_2\n";
    for (unsigned int k = 0; k <= 400; ++k)
      {
        const double t = 0.015 + k * 1e-4;
        out << t << ",0," << f(t) << "," << 0.5 * f(t) << "\n";
      }
    return dir.string();
  }

  std::vector<dem::TwistSegment> first_amplitude()
  {
    dem::TwistSegment s;
    s.drive_start = drive;
    s.t_start = drive;
    s.period = period;
    s.theta0 = theta0;
    return {s};
  }
} // namespace

TEST(SettleCheck, ALinearDriftDoesNotBiasTheProfile)
{
  const auto dir =
    record("linear", [](double t) { return theta0 * (t - 0.015) / period; });
  const auto c = coupling::settle_check(dir, first_amplitude(), 0.015, 2);
  EXPECT_EQ(c.periods, 2u);
  EXPECT_NEAR(c.from, drive - 2 * period, 1e-15);
  EXPECT_NEAR(c.drift, 2 * theta0, 1e-12 * theta0); // the old check: 2.0
  EXPECT_LT(c.ratio, 1e-9);
  EXPECT_NE(coupling::settle_summary(c, "").find("at rest for the profile"),
            std::string::npos);
}

TEST(SettleCheck, AMotionInPhaseWithTheDriveIsFlagged)
{
  const double w = 2.0 * M_PI / period;
  const auto dir = record("in_phase", [w](double t) {
    return 0.1 * theta0 * std::sin(w * (t - drive)) + 3e-6 * t;
  });
  const auto c = coupling::settle_check(dir, first_amplitude(), 0.015, 2);
  EXPECT_NEAR(c.ratio, 0.1, 1e-6);
  EXPECT_NE(coupling::settle_summary(c, "").find("still creeping"),
            std::string::npos);
  // one period only when the settle time holds just one
  const auto one =
    coupling::settle_check(dir, first_amplitude(), drive - 1.5 * period, 2);
  EXPECT_EQ(one.periods, 1u);
  EXPECT_NEAR(one.ratio, 0.1, 1e-6);
}

TEST(SettleCheck, ASettleShorterThanAPeriodIsNotChecked)
{
  const auto dir = record("short", [](double) { return 0.0; });
  const auto c =
    coupling::settle_check(dir, first_amplitude(), drive - 0.5 * period, 2);
  EXPECT_TRUE(std::isnan(c.ratio));
  EXPECT_NE(coupling::settle_summary(c, "").find("not checked"),
            std::string::npos);
}
