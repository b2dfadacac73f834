// The continuum reference run alongside the DEM against Saint-Venant
// torsion: a uniform elastic cylinder (n = 0, no self weight) between a
// fixed base band b0 H and a rigid top band b H deforms over
// L = (1 - b - b0) H; T = G J theta / L, so the lab-way modulus
// T H / (J theta) is G H / L and the G_ref that matches a DEM's lab-way G0
// is G0 L / H. The twist is linear over L (Q2 elements hold it exactly:
// tolerance 1e-8 relative).
#include "coupling/torsion/continuum_alongside.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;

TEST(ContinuumAlongside, UniformElasticMatchesSaintVenant)
{
  coupling::ContinuumAlongsideInput in;
  in.radius = 0.025;
  in.height = 0.1;
  in.band_fraction = 0.1;
  in.base_fraction = 0.1;
  in.pressure_exponent = 0.0;
  in.unit_weight = 0.0;
  in.shear_modulus = 120e6;
  in.reference_strain = 1.0; // practically elastic
  in.refinements = 2;
  const double theta = 1e-6;
  in.theta = {theta};
  const auto c = coupling::run_continuum_alongside(in, 20);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].material_modulus / (0.8 * 120e6), 1.0, 1e-8);
  EXPECT_NEAR(c[0].modulus / 120e6, 1.0, 1e-6);
  const double z0 = 0.01, l = 0.08, r = 0.8 * 0.025;
  for (std::size_t k = 0; k < c[0].z.size(); ++k)
    {
      const double z = c[0].z[k];
      const double expected = z <= z0 + l ? theta * (z - z0) / l : theta;
      EXPECT_NEAR(c[0].twist[k], expected, 1e-8 * theta) << "z = " << z;
      if (z > z0 + 1e-9 && z < z0 + l - 1e-9)
        {
          EXPECT_NEAR(c[0].gamma[k], r * theta / l, 1e-6 * r * theta / l);
        }
    }
}
