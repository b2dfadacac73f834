// The FE cap (coupling/torsion/fe_cap.h): the torsional stiffness of the
// deal.II 3D elastic solid of the default aluminium cap (R = 25 mm, 20 mm
// high) against Saint-Venant's G J / L for a circular cylinder whose end
// faces turn rigidly (science notes 4.2), within 1 %; a stiffer material
// scales it linearly; a clump cap is left without one.
#include "coupling/torsion/fe_cap.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace torshear;

TEST(FeCap, TorsionalStiffnessAgainstSaintVenant)
{
  dem::FeCapInputs cap;
  const auto k = coupling::fe_cap_stiffness(cap, 0.025);
  std::cout << "FE cap: " << k.n_dofs << " dofs, K = " << k.stiffness
            << " N m/rad, G J / L = " << k.analytic << " N m/rad\n";
  EXPECT_NEAR(k.stiffness, k.analytic, 1e-2 * k.analytic);
  cap.young_modulus *= 3.0;
  const auto k3 = coupling::fe_cap_stiffness(cap, 0.025);
  // (each solve to CG's relative tolerance 1e-12 of the load)
  EXPECT_NEAR(k3.stiffness, 3.0 * k.stiffness, 1e-6 * k3.stiffness);
}

TEST(FeCap, OnlyTheFeCapIsSolved)
{
  dem::SpecimenParameters s;
  std::ostringstream log;
  EXPECT_EQ(coupling::with_fe_cap(s, 0.025, log).fe_cap.torsional_stiffness,
            0.0);
  EXPECT_TRUE(log.str().empty());
  s.cap_kind = dem::CapKind::fe;
  EXPECT_GT(coupling::with_fe_cap(s, 0.025, log).fe_cap.torsional_stiffness,
            1e5);
  EXPECT_NE(log.str().find("torsional stiffness"), std::string::npos);
}
