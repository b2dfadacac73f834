// The FE membrane against thin-shell theory (docs/theory/membrane.md,
// "Verification"): a closed-end cylinder under internal pressure (radial
// displacement and hoop stress, 1 %) and a tube twisted by its rings (the
// torque G t 2 pi R^3 theta / H, 2 %), both by dynamic relaxation of the
// explicit model that the DEM steps; and the explicit scheme's energy.
#include "fem/membrane/explicit_membrane.h"
#include "fem/membrane/membrane_output.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

using namespace torshear::fem;

namespace
{
  // a standard latex membrane (ASTM D4767: E_m = 1400 kPa), 0.3 mm, on the
  // study's 50 x 100 mm specimen
  constexpr double R = 0.025, H = 0.1, t = 3.0e-4, E = 1.4e6, nu = 0.5;

  ExplicitMembrane make_membrane(const unsigned int around = 64,
                                 const unsigned int along = 32)
  {
    CylinderSurface g;
    g.radius = R;
    g.height = H;
    g.n_around = around;
    g.n_along = along;
    dealii::Triangulation<2, 3> tria;
    make_cylinder_surface(g, tria);
    return ExplicitMembrane(make_kernel_data(tria),
                            SvkMembraneMaterial::from(E, nu, t, 930.0));
  }

  bool at_bottom(const double z)
  {
    return z < 1e-9;
  }
  bool at_top(const double z)
  {
    return z > H - 1e-9;
  }
} // namespace

TEST(FeMembrane, NormalPointsOutwardsAndMassIsTheSheets)
{
  const auto m = make_membrane();
  const auto &k = m.kernel();
  double mass = 0.0;
  for (const double v : m.mass())
    mass += v;
  // a 64-gon's perimeter is 0.04 % short of the circle's
  EXPECT_NEAR(mass / (930.0 * t * 2 * M_PI * R * H), 1.0, 1e-3);
  for (unsigned int q = 0; q < k.frame.size(); q += 7)
    {
      const unsigned int c = q / k.q_per_cell, n = k.cells[c][0];
      EXPECT_GT(k.frame[q][6] * k.x0[n] + k.frame[q][7] * k.y0[n], 0.0);
    }
}

// Closed ends: hoop force p R, axial p R / 2, so u_r = p R^2 (1 - nu/2)/(E t)
TEST(FeMembrane, PressurisedCylinderMatchesThinShellTheory)
{
  auto m = make_membrane();
  const double p = 10.0; // strain 6e-4: geometric nonlinearity ~1e-3
  m.hold(0, NodeHold::axial_held, at_bottom);
  m.set_pressure(-p); // inside pushes outwards
  unsigned int n_top = 0;
  for (unsigned int n = 0; n < m.kernel().n_nodes; ++n)
    n_top += at_top(m.kernel().z0[n]);
  for (unsigned int n = 0; n < m.kernel().n_nodes; ++n)
    if (at_top(m.kernel().z0[n]))
      m.external_force().z[n] = p * M_PI * R * R / n_top; // the end cap
  m.set_mass_damping(1500.0);
  m.relax(m.stable_time_step(), 1e-9, 200000);

  const double u_theory = p * R * R * (1.0 - nu / 2) / (E * t);
  double u = 0.0;
  unsigned int n_mid = 0;
  for (unsigned int n = 0; n < m.kernel().n_nodes; ++n)
    if (std::abs(m.kernel().z0[n] - H / 2) < 1e-9)
      {
        u += std::hypot(m.position().x[n], m.position().y[n]) - R;
        ++n_mid;
      }
  u /= n_mid;
  std::cout << "u_r / theory " << u / u_theory << "\n";
  EXPECT_NEAR(u / u_theory, 1.0, 0.01) << "u_r = " << u << " m";
  const auto forces =
    cell_membrane_forces(m.kernel(), m.material(), m.position());
  const auto &mid = forces[forces.size() / 2];
  std::cout << "hoop / theory " << mid.hoop / (p * R) << ", axial / theory "
            << mid.axial / (p * R / 2) << "\n";
  EXPECT_NEAR(mid.hoop / (p * R), 1.0, 0.01);
  EXPECT_NEAR(mid.axial / (p * R / 2), 1.0, 0.01);
  EXPECT_NEAR(m.ring_axial_force(0) / (p * M_PI * R * R), -1.0, 0.01);
}

TEST(FeMembrane, TwistedTubeTorqueMatchesThinTubeTheory)
{
  auto m = make_membrane();
  const double theta = 1e-3;
  m.hold(0, NodeHold::sealed, at_bottom);
  m.hold(1, NodeHold::sealed, at_top);
  RingMotion twist;
  twist.angle = theta;
  m.set_ring_motion(1, twist);
  m.hold(1, NodeHold::sealed, at_top); // placed at the twist
  m.set_mass_damping(1500.0);
  m.relax(m.stable_time_step(), 1e-9, 200000);
  const double G = E / (2 * (1 + nu));
  const double T = G * t * 2 * M_PI * R * R * R * theta / H;
  std::cout << "torque / theory " << m.ring_torque(1) / T << "\n";
  EXPECT_NEAR(m.ring_torque(1) / T, 1.0, 0.02);
  // what is left is the mesh's 64-gon: Bredt's thin tube T = 4 A^2 G t
  // theta / (L H) with its area A and perimeter L (0.28 % below the circle)
  const double n = 64, A = 0.5 * n * R * R * std::sin(2 * M_PI / n),
               L = 2 * n * R * std::sin(M_PI / n);
  EXPECT_NEAR(m.ring_torque(1) / (4 * A * A * G * t * theta / (L * H)), 1.0,
              1e-3);
  EXPECT_NEAR(m.ring_torque(0) / m.ring_torque(1), -1.0, 1e-6);
}

// Undamped and unloaded, a free vibration keeps its energy
TEST(FeMembrane, ExplicitSchemeConservesEnergy)
{
  auto m = make_membrane(32, 16);
  m.hold(0, NodeHold::sealed, at_bottom);
  m.hold(1, NodeHold::sealed, at_top);
  RingMotion twist;
  twist.angle = 1e-3;
  m.set_ring_motion(1, twist);
  m.hold(1, NodeHold::sealed, at_top);
  // the top ring twisted at once: the membrane vibrates between its
  // sealed rings from the strain of the cells next to the top ring
  const double dt = 0.2 * m.stable_time_step();
  const double e0 = strain_energy(m.kernel(), m.material(), m.position());
  double e_min = e0, e_max = e0;
  // the energy at x_n: U(x_n) + K(v_n), v_n = (v_n-1/2 + v_n+1/2) / 2
  NodalVectors before = m.velocity();
  for (unsigned int k = 0; k < 2000; ++k)
    {
      const double u = strain_energy(m.kernel(), m.material(), m.position());
      m.step(dt);
      double kinetic = 0.0;
      const auto &v = m.velocity();
      for (unsigned int n = 0; n < m.kernel().n_nodes; ++n)
        kinetic += 0.125 * m.mass()[n] *
                   (std::pow(before.x[n] + v.x[n], 2) +
                    std::pow(before.y[n] + v.y[n], 2) +
                    std::pow(before.z[n] + v.z[n], 2));
      before = v;
      if (k == 0)
        continue; // the first half step starts from rest
      e_min = std::min(e_min, u + kinetic);
      e_max = std::max(e_max, u + kinetic);
    }
  std::cout << "energy band " << (e_max - e_min) / e0 << " of the initial\n";
  EXPECT_LT((e_max - e_min) / e0, 1e-2);
}

// The snapshot ParaView reads: the displacement field at the nodes (a tube
// twisted by its rings), the membrane forces per cell, a PVD index
TEST(FeMembrane, SnapshotHoldsTheFields)
{
  CylinderSurface g;
  g.radius = R;
  g.height = H;
  g.n_around = 16;
  g.n_along = 4;
  dealii::Triangulation<2, 3> tria;
  make_cylinder_surface(g, tria);
  ExplicitMembrane m(make_kernel_data(tria),
                     SvkMembraneMaterial::from(E, nu, t, 930.0));
  m.hold(0, NodeHold::sealed, at_bottom);
  RingMotion twist;
  twist.angle = 1e-3;
  m.set_ring_motion(1, twist);
  m.hold(1, NodeHold::sealed, at_top);
  m.set_mass_damping(1500.0);
  m.relax(m.stable_time_step(), 1e-6, 200000);
  const std::string dir = "membrane_snapshot_out";
  std::filesystem::remove_all(dir);
  MembraneOutput out(tria, dir);
  out.write(m, 0.0);
  const std::string file = out.write(m, 1e-3);
  std::ifstream f(file);
  const std::string text((std::istreambuf_iterator<char>(f)),
                         std::istreambuf_iterator<char>());
  for (const char *field :
       {"displacement", "hoop_force_N_per_m", "axial_force_N_per_m"})
    EXPECT_NE(text.find(field), std::string::npos) << field;
  EXPECT_NE(text.find("NumberOfCells=\"64\""), std::string::npos);
  std::ifstream pvd(dir + "/membrane.pvd");
  const std::string index((std::istreambuf_iterator<char>(pvd)),
                          std::istreambuf_iterator<char>());
  EXPECT_NE(index.find("membrane_00001.vtu"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/membrane.pvd.part"));
}

// The tension field (docs/theory/membrane.md, "Wrinkling"): S's negative
// principal values are zero, the positive one keeps its value and
// direction; exact cases to round-off.
TEST(FeMembrane, TensionFieldDropsCompressionOnly)
{
  // biaxial tension: unchanged
  double a[3] = {3.0, 1.0, 0.5};
  SvkMembraneMaterial::tension_only(a);
  EXPECT_EQ(a[0], 3.0);
  EXPECT_EQ(a[1], 1.0);
  EXPECT_EQ(a[2], 0.5);
  // biaxial compression: slack
  double b[3] = {-3.0, -1.0, 0.5};
  SvkMembraneMaterial::tension_only(b);
  EXPECT_EQ(b[0], 0.0);
  EXPECT_EQ(b[1], 0.0);
  EXPECT_EQ(b[2], 0.0);
  // pure shear tau: taut at 45 degrees with tau, S = tau/2 [1 1; 1 1]
  const double tau = 2.0;
  double c[3] = {0.0, 0.0, tau};
  SvkMembraneMaterial::tension_only(c);
  for (const double v : c)
    EXPECT_NEAR(v, 0.5 * tau, 1e-15);
  // principal values 5 and -2 at angle 0.3 rad: s1 n n^T remains
  const double s1 = 5.0, s2 = -2.0, th = 0.3, co = std::cos(th),
               si = std::sin(th);
  double d[3] = {s1 * co * co + s2 * si * si, s1 * si * si + s2 * co * co,
                 (s1 - s2) * co * si};
  SvkMembraneMaterial::tension_only(d);
  EXPECT_NEAR(d[0], s1 * co * co, 1e-14);
  EXPECT_NEAR(d[1], s1 * si * si, 1e-14);
  EXPECT_NEAR(d[2], s1 * co * si, 1e-14);
  // uniaxial along 2 with S12 = 0 (the other branch of the eigenvector)
  double e[3] = {-1.0, 4.0, 0.0};
  SvkMembraneMaterial::tension_only(e);
  EXPECT_EQ(e[0], 0.0);
  EXPECT_NEAR(e[1], 4.0, 1e-15);
  EXPECT_EQ(e[2], 0.0);
}
