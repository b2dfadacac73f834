// The FE membrane stepped with the DEM (coupling/exchange/fe_membrane_body):
// beads poured into it come to rest inside it, and their weight is carried
// by the base and by the membrane's rings (vertical force balance, 1 %).
#include "../common/case_loader.h"
#include "coupling/exchange/fe_membrane_body.h"
#include "dem/dem_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace torshear;

TEST(FeMembraneDem, PouredColumnRestsInsideAndBalancesItsWeight)
{
  dem::DemSolver s(
    test_support::load_case("examples/verification/fe_membrane_column.prm"));
  constexpr double R = 0.01, H = 0.04;
  fem::CylinderSurface g;
  g.radius = R;
  g.height = H;
  g.n_around = 32;
  g.n_along = 20;
  dealii::Triangulation<2, 3> tria;
  fem::make_cylinder_surface(g, tria);
  const double e_m = 1.4e6, nu_m = 0.5; // latex, ASTM D4767
  fem::ExplicitMembrane m(fem::make_kernel_data(tria),
                          fem::SvkMembraneMaterial::from(e_m, nu_m, 3e-4,
                                                         930.0));
  m.hold(0, fem::NodeHold::sealed, [](double z) { return z < 1e-9; });
  m.hold(1, fem::NodeHold::sealed, [=](double z) { return z > H - 1e-9; });
  m.set_mass_damping(300.0);
  // the membrane's internal forces every 10 DEM steps (1.5e-5 s; its
  // stable step is 2.2e-5 s)
  const unsigned int substeps = 10;
  ASSERT_LT(substeps * s.time_step(), m.stable_time_step());
  auto body = std::make_shared<coupling::FeMembraneBody>(
    std::move(m), coupling::membrane_contact_modulus(6.3e8, 0.256, e_m, nu_m),
    2e-4, 0.2, substeps);
  s.attach(body);
  const double e_start = s.energies().total();
  while (s.time() < s.parameters().end_time)
    s.run_steps(1000);

  const auto &p = s.particles();
  double weight = 0.0, outside = -R, v2 = 0.0;
  for (unsigned int i = 0; i < p.n_local; ++i)
    {
      weight += p.mass[i] * 9.81;
      outside = std::max(outside, std::hypot(p.x[i], p.y[i]) - R);
      v2 += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    }
  const double base = -s.plane_force(0)[2];
  const double rings = body->ring_axial_force(0) + body->ring_axial_force(1);
  std::cout << "weight " << weight << " N: base " << base / weight
            << ", membrane rings " << rings / weight << "; rms speed "
            << std::sqrt(v2 / p.n_local) << " m/s; contacts with the membrane "
            << body->n_contacts() << ", largest overlap "
            << body->contact().largest_overlap() << " m; centres beyond R by "
            << outside << " m; energy " << e_start << " -> "
            << s.energies().total() << " J\n";
  EXPECT_LT(outside, 0.0); // every centre inside the membrane
  EXPECT_GT(body->n_contacts(), 10u);
  EXPECT_LT(std::sqrt(v2 / p.n_local), 1e-3); // at rest
  EXPECT_NEAR((base + rings) / weight, 1.0, 0.01);
  // the budget closes: membrane and contact energies count, the dissipated
  // energy does not yet include the membrane's damping, so total <= start
  EXPECT_LE(s.energies().total(), e_start * (1 + 1e-6));
}
