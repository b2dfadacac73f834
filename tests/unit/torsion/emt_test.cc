#include "coupling/torsion/torsion_results.h"

#include <gtest/gtest.h>


// Effective medium theory against the values computed in the science
// notes (3.7) for soda-lime glass (E = 70 GPa, nu = 0.23, Gs = 28.5 GPa),
// phi = 0.62, P = 100 kPa: Z = 6 gives G_rough = 304 MPa, G_smooth =
// 132 MPa; Z = 4.5 gives 251 and 109 MPa (printed to 3 digits: 0.5 %).
TEST(TorsionResults, EffectiveMediumTheoryMatchesPublishedNumbers)
{
  using torshear::coupling::emt_shear_modulus;
  EXPECT_NEAR(emt_shear_modulus(0.62, 6.0, 28.5e9, 0.23, 1e5, true), 304e6,
              0.005 * 304e6);
  EXPECT_NEAR(emt_shear_modulus(0.62, 6.0, 28.5e9, 0.23, 1e5, false), 132e6,
              0.005 * 132e6);
  EXPECT_NEAR(emt_shear_modulus(0.62, 4.5, 28.5e9, 0.23, 1e5, true), 251e6,
              0.005 * 251e6);
  EXPECT_NEAR(emt_shear_modulus(0.62, 4.5, 28.5e9, 0.23, 1e5, false), 109e6,
              0.005 * 109e6);
}
