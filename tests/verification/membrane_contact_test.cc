// Spheres against the FE membrane (docs/theory/membrane.md, "Contact"): one
// sphere pressed into a cell (Hertz force against the tangent plane, force
// and moment balance with the nodes to round-off) and an elastic sphere
// bouncing off the pressurised membrane (total energy: sphere, membrane,
// contact and the pressure's potential p V, within 1e-3 of the impact's
// kinetic energy).
#include "coupling/exchange/membrane_contact.h"
#include "fem/membrane/explicit_membrane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace torshear;

namespace
{
  constexpr double R = 0.025, H = 0.1, t = 3.0e-4, E = 1.4e6, nu = 0.5;
  constexpr unsigned int n_around = 64, n_along = 32;

  fem::ExplicitMembrane make_membrane()
  {
    fem::CylinderSurface g;
    g.radius = R;
    g.height = H;
    g.n_around = n_around;
    g.n_along = n_along;
    dealii::Triangulation<2, 3> tria;
    fem::make_cylinder_surface(g, tria);
    return fem::ExplicitMembrane(fem::make_kernel_data(tria),
                                 fem::SvkMembraneMaterial::from(E, nu, t,
                                                                930.0));
  }

  // a glass bead on latex
  const double e_star = coupling::membrane_contact_modulus(70e9, 0.22, E, nu);

  struct Sphere
  {
    double x, y, z, r, fx = 0, fy = 0, fz = 0;
    coupling::SphereView view()
    {
      coupling::SphereView v;
      v.n = 1;
      v.x = &x;
      v.y = &y;
      v.z = &z;
      v.radius = &r;
      v.fx = &fx;
      v.fy = &fy;
      v.fz = &fz;
      return v;
    }
  };
} // namespace

TEST(MembraneContact, PressedSphereHertzForceAndBalance)
{
  const auto m = make_membrane();
  coupling::MembraneContact contact(m.kernel(), e_star, 1e-4);
  // inside the middle of a cell: its plane is R cos(pi/64) from the axis
  const double phi = M_PI / n_around, delta = 2e-5, r = 1e-3;
  const double rho = R * std::cos(phi) - r + delta;
  Sphere s{rho * std::cos(phi), rho * std::sin(phi), H / 2 + H / n_along / 2,
           r};
  fem::NodalVectors f;
  f.assign(m.kernel().n_nodes);
  auto view = s.view();
  ASSERT_EQ(contact.add_forces(view, m.position(), f), 1u);
  const double hertz = 4.0 / 3.0 * e_star * std::sqrt(r * delta) * delta;
  EXPECT_NEAR(contact.largest_overlap() / delta, 1.0, 1e-9);
  EXPECT_NEAR(std::hypot(s.fx, s.fy, s.fz) / hertz, 1.0, 1e-9);
  // along the cell's normal, inwards
  EXPECT_NEAR(s.fx / hertz, -std::cos(phi), 1e-9);
  EXPECT_NEAR(s.fy / hertz, -std::sin(phi), 1e-9);
  double sum[3] = {s.fx, s.fy, s.fz}, moment[3] = {0, 0, 0};
  // the sphere's force acts through its centre
  moment[0] = s.y * s.fz - s.z * s.fy;
  moment[1] = s.z * s.fx - s.x * s.fz;
  moment[2] = s.x * s.fy - s.y * s.fx;
  const auto &x = m.position();
  for (unsigned int n = 0; n < m.kernel().n_nodes; ++n)
    {
      sum[0] += f.x[n];
      sum[1] += f.y[n];
      sum[2] += f.z[n];
      moment[0] += x.y[n] * f.z[n] - x.z[n] * f.y[n];
      moment[1] += x.z[n] * f.x[n] - x.x[n] * f.z[n];
      moment[2] += x.x[n] * f.y[n] - x.y[n] * f.x[n];
    }
  for (unsigned int d = 0; d < 3; ++d)
    {
      EXPECT_LT(std::abs(sum[d]), 1e-14 * hertz);
      EXPECT_LT(std::abs(moment[d]), 1e-14 * hertz * H);
    }
  // a sphere that does not reach the membrane has no contact
  s.x *= 0.9;
  s.y *= 0.9;
  view = s.view();
  EXPECT_EQ(contact.add_forces(view, m.position(), f), 0u);
}

TEST(MembraneContact, SphereCannotLeakThroughTheMembrane)
{
  const auto m = make_membrane();
  coupling::MembraneContact contact(m.kernel(), e_star, 1e-3);
  // its centre 0.1 mm beyond the membrane: pushed back inwards, with the
  // overlap r + d
  const double r = 1e-3;
  Sphere s{R * std::cos(M_PI / n_around) + 1e-4, 0.0, H / 2, r};
  s.y = 0.0;
  fem::NodalVectors f;
  f.assign(m.kernel().n_nodes);
  auto view = s.view();
  ASSERT_EQ(contact.add_forces(view, m.position(), f), 1u);
  EXPECT_LT(s.fx, 0.0);
  EXPECT_GT(contact.largest_overlap(), r);
}

TEST(MembraneContact, BouncingSphereConservesEnergy)
{
  auto m = make_membrane();
  m.hold(0, fem::NodeHold::sealed, [](double z) { return z < 1e-9; });
  m.hold(1, fem::NodeHold::sealed, [](double z) { return z > H - 1e-9; });
  const double p_in = 100.0; // strain 0.6 %
  m.set_pressure(-p_in);
  m.set_mass_damping(1500.0);
  m.relax(m.stable_time_step(), 1e-10, 400000);
  m.set_mass_damping(0.0);

  const double r = 1e-3, mass = 2500.0 * 4.0 / 3.0 * M_PI * r * r * r;
  const double v0 = 0.05;
  double rim = 0.0; // the bulged membrane's radius at mid-height
  for (unsigned int n = 0; n < m.kernel().n_nodes; ++n)
    if (std::abs(m.kernel().z0[n] - H / 2) < 1e-9)
      rim = std::max(rim, std::hypot(m.position().x[n], m.position().y[n]));
  const double phi = M_PI / n_around; // towards a cell's middle
  const double rho = rim * std::cos(phi) - r - 2e-4;
  Sphere s{rho * std::cos(phi), rho * std::sin(phi), H / 2 + H / n_along / 2,
           r};
  double vx = v0 * std::cos(phi), vy = v0 * std::sin(phi), vz = 0.0;
  coupling::MembraneContact contact(m.kernel(), e_star, 2e-4);
  const double dt = 1e-6, k0 = 0.5 * mass * v0 * v0;
  const auto energy = [&](const fem::NodalVectors &v_before, double svx,
                          double svy, double svz) {
    // kinetic energy at x_n from the mean of the half-step velocities
    double e = 0.5 * mass * (svx * svx + svy * svy + svz * svz);
    const auto &v = m.velocity();
    for (unsigned int n = 0; n < m.kernel().n_nodes; ++n)
      e += 0.125 * m.mass()[n] *
           (std::pow(v_before.x[n] + v.x[n], 2) +
            std::pow(v_before.y[n] + v.y[n], 2) +
            std::pow(v_before.z[n] + v.z[n], 2));
    return e;
  };
  unsigned int steps = 0;
  double e_min = 1e300, e_max = -1e300;
  bool touched = false;
  for (unsigned int k = 0; k < 40000; ++k)
    {
      s.fx = s.fy = s.fz = 0.0;
      auto &fm = m.external_force();
      fm.assign(m.kernel().n_nodes);
      auto view = s.view();
      const unsigned int nc = contact.add_forces(view, m.position(), fm);
      touched = touched || nc > 0;
      const bool measure = k % 10 == 1; // the energy every 10th step
      const double u =
        !measure ? 0.0 :
                   fem::strain_energy(m.kernel(), m.material(), m.position()) +
                     contact.elastic_energy() +
                     (-p_in) * fem::enclosed_volume(m.kernel(), m.position());
      const fem::NodalVectors v_before = m.velocity();
      const double svx = vx, svy = vy, svz = vz;
      m.step(dt);
      vx += dt * s.fx / mass;
      vy += dt * s.fy / mass;
      vz += dt * s.fz / mass;
      s.x += dt * vx;
      s.y += dt * vy;
      s.z += dt * vz;
      if (measure)
        {
          const double e = u + energy(v_before, 0.5 * (svx + vx),
                                      0.5 * (svy + vy), 0.5 * (svz + vz));
          e_min = std::min(e_min, e);
          e_max = std::max(e_max, e);
        }
      steps = k;
      if (touched && nc == 0 && vx * std::cos(phi) < 0.0)
        break;
    }
  ASSERT_TRUE(touched);
  EXPECT_LT(vx * std::cos(phi) + vy * std::sin(phi), 0.0) << "no rebound";
  std::cout << "energy band " << (e_max - e_min) / k0
            << " of the impact's kinetic energy; rebound speed "
            << std::hypot(vx, vy, vz) / v0 << " of the impact, " << steps
            << " steps\n";
  EXPECT_LT((e_max - e_min) / k0, 1e-3);
}

// The node penalty (docs/theory/membrane.md, "Contact"): a grain larger than
// the cells pressed into the membrane pushes every node within r + t/2 out
// along the line from its centre with k_a A_n delta; the grain takes the
// sum, so forces and moments balance to round-off, and a node's force is
// the law's to 1e-12.
TEST(MembraneContact, NodePenaltyOnAGrainLargerThanTheCells)
{
  auto m = make_membrane();
  coupling::MembraneContact contact(m.kernel(), e_star, 1e-3);
  const double k_a = E / t;
  std::vector<double> area(m.mass());
  for (auto &a : area)
    a /= 930.0 * t;
  contact.use_node_penalty(k_a, area, 0.5 * t);
  // an 8 mm grain (cells 2.45 x 3.1 mm) centred on node column 0 at
  // mid-height, 1 mm into it: it reaches the two neighbours around too
  const double r = 4e-3, depth = 1e-3;
  Sphere s{R - r - 0.5 * t + depth, 0.0, H / 2, r};
  fem::NodalVectors f;
  f.assign(m.kernel().n_nodes);
  auto view = s.view();
  ASSERT_EQ(contact.add_forces(view, m.position(), f), 1u);
  const auto &x = m.position();
  double sum[3] = {s.fx, s.fy, s.fz}, moment[3];
  moment[0] = s.y * s.fz - s.z * s.fy;
  moment[1] = s.z * s.fx - s.x * s.fz;
  moment[2] = s.x * s.fy - s.y * s.fx;
  unsigned int pushed = 0;
  double expected_largest = 0.0;
  for (unsigned int n = 0; n < m.kernel().n_nodes; ++n)
    {
      const double d = std::hypot(x.x[n] - s.x, x.y[n] - s.y, x.z[n] - s.z);
      const double overlap = r + 0.5 * t - d;
      const double fn = std::hypot(f.x[n], f.y[n], f.z[n]);
      if (overlap > 0.0)
        {
          ++pushed;
          EXPECT_NEAR(fn / (k_a * area[n] * overlap), 1.0, 1e-12);
          // outwards along the line from the centre
          EXPECT_NEAR((f.x[n] * (x.x[n] - s.x) + f.y[n] * (x.y[n] - s.y) +
                       f.z[n] * (x.z[n] - s.z)) /
                        (fn * d),
                      1.0, 1e-12);
          expected_largest = std::max(expected_largest, overlap);
        }
      else
        EXPECT_EQ(fn, 0.0);
      sum[0] += f.x[n];
      sum[1] += f.y[n];
      sum[2] += f.z[n];
      moment[0] += x.y[n] * f.z[n] - x.z[n] * f.y[n];
      moment[1] += x.z[n] * f.x[n] - x.x[n] * f.z[n];
      moment[2] += x.x[n] * f.y[n] - x.y[n] * f.x[n];
    }
  EXPECT_EQ(pushed, 3u); // larger than a cell: more than one node
  EXPECT_NEAR(contact.largest_overlap(), expected_largest, 1e-15);
  EXPECT_NEAR(contact.largest_overlap(), depth, 1e-12); // the node at y = 0
  const double scale = std::abs(s.fx);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(s.fx, 0.0); // the grain is pushed inwards
  for (unsigned int d = 0; d < 3; ++d)
    {
      EXPECT_LT(std::abs(sum[d]), 1e-14 * scale);
      EXPECT_LT(std::abs(moment[d]), 1e-14 * scale * H);
    }
}
