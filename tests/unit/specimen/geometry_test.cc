#include "common/errors.h"
#include "dem/specimen/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;

// The study's membrane: 110 rings x 154 spheres of 1 mm on R = 25 mm,
// H = 110 mm (table 4.5) = 16940 spheres, tributary area 2 pi R H / N.
TEST(SpecimenGeometry, StudyMembraneLayout)
{
  const auto m = dem::membrane(0.025, 0.11, 110, 154, 1e-3, "membrane");
  ASSERT_EQ(m.centres.size(), 16940u);
  EXPECT_NEAR(m.tributary_area, 2 * M_PI * 0.025 * 0.11 / 16940, 1e-18);
  for (const auto &c : m.centres)
    EXPECT_NEAR(std::hypot(c[0], c[1]), 0.025, 1e-15);
  // neighbours in a ring are 2 pi R / 154 = 1.02 mm apart: no overlap
  const auto &a = m.centres[0], &b = m.centres[1];
  EXPECT_GE(std::hypot(a[0] - b[0], a[1] - b[1]), 1e-3);
  // odd rings are turned by half a spacing
  EXPECT_NEAR(std::atan2(m.centres[154][1], m.centres[154][0]), M_PI / 154,
              1e-12);
  EXPECT_THROW(dem::membrane(0.025, 0.11, 110, 200, 1e-3, "membrane"),
               InputError);
}

// The cap clump: 3 discs of 16 rings (ring radii 23.5 ... 1 mm, see the
// study's contradiction C12); with 1.5 mm spacing along the rings (the ring
// pitch) it has 2448 spheres against the study's 2442 (0.25 %); with 1 mm
// spacing (touching spheres) it would have about 3670.
TEST(SpecimenGeometry, CapClumpCount)
{
  const auto c = dem::cap_clump(23.5e-3, 1e-3, 16, 3, 1e-3, 1.5e-3, 0.1);
  EXPECT_NEAR(static_cast<double>(c.size()), 2442.0, 0.005 * 2442);
  const auto dense = dem::cap_clump(23.5e-3, 1e-3, 16, 3, 1e-3, 1e-3, 0.1);
  EXPECT_GT(dense.size(), 3600u);
  double zmax = 0;
  for (const auto &p : c)
    zmax = std::max(zmax, p[2]);
  EXPECT_NEAR(zmax, 0.1 + 2.5e-3, 1e-15); // three layers of 1 mm spheres
}
