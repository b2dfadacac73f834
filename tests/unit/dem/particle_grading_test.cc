#include "common/errors.h"
#include "dem/particle_grading.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;

namespace
{
  // G1 of the reference study (table 4.2; data/material/material.json)
  const std::string g1 = "3.8e-3 4.4e-3 0.276; 3.4e-3 4.0e-3 0.380; "
                         "2.85e-3 3.45e-3 0.344";
} // namespace

// Non-overlapping ranges, so every drawn diameter can be binned: the mass
// fractions of the drawn specimen match the grading to within the sampling
// error of 5000 draws (0.01 absolute).
TEST(ParticleGrading, DrawnMassFractionsFollowTheGrading)
{
  const auto g =
    dem::parse_grading("1e-3 2e-3 0.2; 2e-3 3e-3 0.3; 3e-3 4e-3 0.5", "g");
  const auto d = dem::draw_diameters(g, 5000, 11);
  ASSERT_EQ(d.size(), 5000u);
  double mass[3] = {0, 0, 0}, total = 0;
  for (const double x : d)
    {
      const int k = std::min(2, static_cast<int>(std::floor(x / 1e-3)) - 1);
      mass[k] += x * x * x;
      total += x * x * x;
    }
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(mass[k] / total, g[k].mass_fraction, 0.01) << "range " << k;
}

TEST(ParticleGrading, G1DiametersStayInTheirRangesAndFollowTheSeed)
{
  const auto g = dem::parse_grading(g1, "grading");
  const auto d = dem::draw_diameters(g, 5100, 7);
  ASSERT_EQ(d.size(), 5100u);
  for (const double x : d)
    {
      EXPECT_GE(x, 2.85e-3);
      EXPECT_LE(x, 4.4e-3);
    }
  EXPECT_EQ(d, dem::draw_diameters(g, 5100, 7)); // same seed, same specimen
  EXPECT_NE(d, dem::draw_diameters(g, 5100, 8));
}

TEST(ParticleGrading, NumberFractionsOfEqualMassesFavourSmallSizes)
{
  const auto g = dem::parse_grading("1e-3 1e-3 0.5; 2e-3 2e-3 0.5", "g");
  const auto n = dem::number_fractions(g);
  EXPECT_NEAR(n[0] / n[1], 8.0, 1e-12); // (2/1)^3
  // mean volume: (8 pi/6 (1e-3)^3 + pi/6 (2e-3)^3) / 9
  EXPECT_NEAR(dem::mean_particle_volume(g),
              (8.0 * M_PI / 6.0 * 1e-9 + M_PI / 6.0 * 8e-9) / 9.0, 1e-24);
}

TEST(ParticleGrading, BadGradingsNameThePathAndTheRange)
{
  auto message = [](const std::string &text) {
    try
      {
        dem::parse_grading(text, "dem/particles/insertion/grading");
      }
    catch (const InputError &e)
      {
        return std::string(e.what());
      }
    return std::string();
  };
  const auto sum = message("1e-3 2e-3 0.5; 2e-3 3e-3 0.4");
  EXPECT_NE(sum.find("sum to 0.9"), std::string::npos) << sum;
  EXPECT_NE(sum.find("dem/particles/insertion/grading"), std::string::npos);
  EXPECT_NE(message("3e-3 2e-3 1").find("d_min <= d_max"), std::string::npos);
  EXPECT_NE(message("1e-3 2e-3").find("d_min d_max mass_fraction"),
            std::string::npos);
  EXPECT_THROW(
    dem::count_for_void_ratio(dem::parse_grading(g1, "g"), 0.2, 1.0,
                              "dem/particles/insertion/target void ratio"),
    InputError);
}
