// Specimen measurements on configurations with a known answer.
#include "../../common/scenario.h"
#include "dem/dem_solver.h"
#include "dem/particle_insertion.h"
#include "dem/specimen/boundary_torques.h"
#include "dem/specimen/measurement.h"
#include "dem/specimen/state.h"
#include "dem/wall_forces.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;

// Simple cubic lattice, every neighbour overlapping by delta: each interior
// particle carries 6 contacts of force F, so sigma = -F / d^2 I (tension
// positive), with d the spacing; the box of the central 3 x 3 x 3 cells has
// void ratio d^3 / (4/3 pi r^3) - 1.
TEST(SpecimenMeasurement, HydrostaticLatticeStressVoidRatioCoordination)
{
  auto m = test_support::glass(0.2, 0.2);
  auto prm = test_support::scenario(m);
  const double r = 1.5e-3, delta = 2e-6, d = 2 * r - delta;
  dem::ParticleArrays p;
  unsigned int id = 0;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j)
      for (int k = 0; k < 7; ++k)
        p.add(id++, i * d, j * d, k * d, r, m.density, 0);
  const dem::DemSolver s(prm, &p);
  const auto contacts = s.contact_forces();
  EXPECT_EQ(contacts.size(), 3u * 7 * 7 * 6);
  EXPECT_NEAR(dem::coordination_number(contacts, 343), 2.0 * 882 / 343, 1e-12);
  const double e_star =
    m.young_modulus / (2 * (1 - m.poisson_ratio * m.poisson_ratio));
  const double f = 4.0 / 3.0 * e_star * std::sqrt(r / 2) * std::pow(delta, 1.5);
  const dem::MeasurementBox box{{{1.5 * d, 1.5 * d, 1.5 * d}},
                                {{4.5 * d, 4.5 * d, 4.5 * d}}};
  const auto sigma = dem::local_stress(s.particles(), contacts, box);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(sigma[3 * a + b], a == b ? -f / (d * d) : 0.0,
                  1e-9 * f / (d * d));
  EXPECT_NEAR(dem::mean_stress(sigma), f / (d * d), 1e-9 * f / (d * d));
  EXPECT_NEAR(dem::void_ratio(s.particles(), box),
              d * d * d / (4.0 / 3.0 * M_PI * r * r * r) - 1.0, 1e-12);
}

// The same lattice standing on a glass plane that every bottom sphere
// overlaps by delta: the plane pushes each with the Hertz force of a
// sphere on a half-space, f_w = 4/3 E* sqrt(r) delta^1.5 = sqrt(2) f, at the
// arm r - delta/2 = d/2, so the bottom layer's sigma_zz is
// -(f + f_w) (d/2) / d^3. Without the wall contacts Love-Weber would give
// only -f (d/2) / d^3.
TEST(SpecimenMeasurement, WallContactsEnterTheLoveWeberStress)
{
  auto m = test_support::glass(0.2, 0.2);
  auto prm = test_support::scenario(m);
  const double r = 1.5e-3, delta = 2e-6, d = 2 * r - delta;
  test_support::add_plane(prm, 0.0, 0.0, -(r - delta), 0.0, 0.0, 1.0);
  dem::ParticleArrays p;
  unsigned int id = 0;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j)
      for (int k = 0; k < 3; ++k)
        p.add(id++, i * d, j * d, k * d, r, m.density, 0);
  const dem::DemSolver s(prm, &p);
  const auto walls = s.wall_contact_forces();
  ASSERT_EQ(walls.size(), 49u);
  const double e_star =
    m.young_modulus / (2 * (1 - m.poisson_ratio * m.poisson_ratio));
  const double f = 4.0 / 3.0 * e_star * std::sqrt(r / 2) * std::pow(delta, 1.5);
  const double f_w = 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(delta, 1.5);
  for (const auto &c : walls)
    {
      EXPECT_EQ(c.id_j, dem::wall_partner_id);
      EXPECT_NEAR(c.fz, f_w, 1e-9 * f_w);
      EXPECT_NEAR(c.cz, -0.5 * d, 1e-15);     // centre of the overlap
      EXPECT_NEAR(c.zj, -(r - delta), 1e-15); // the plane
    }
  auto all = s.contact_forces();
  all.insert(all.end(), walls.begin(), walls.end());
  // the bottom layer's interior 5 x 5 particles
  const dem::MeasurementBox box{{{0.5 * d, 0.5 * d, -0.5 * d}},
                                {{5.5 * d, 5.5 * d, 0.5 * d}}};
  const auto sigma = dem::local_stress(s.particles(), all, box);
  const double expected = -(f + f_w) * 0.5 * d / (d * d * d);
  EXPECT_NEAR(sigma[8], expected, 1e-9 * std::abs(expected));
}

// A packing rotated rigidly by theta(z) = k z: the mean twist of each strip
// is k times the mean height of its particles, and gamma = r k.
TEST(SpecimenMeasurement, RigidlyRotatedPackingGivesLinearTwist)
{
  dem::DemParameters::Insertion spec;
  spec.n_particles = 600;
  spec.radius_min = spec.radius_max = 1.5e-3;
  spec.region = dem::InsertionRegion::cylinder;
  spec.cylinder_radius = 0.025;
  spec.cylinder_z_min = 0.0;
  spec.cylinder_z_max = 0.1;
  dem::ParticleArrays p;
  dem::insert_particles(spec, 0, 2500.0, p);
  std::vector<double> xr(p.x), yr(p.y);
  const double k = 0.02; // [rad/m]
  for (unsigned int i = 0; i < p.size(); ++i)
    {
      const double t = k * p.z[i], c = std::cos(t), s = std::sin(t);
      const double x = p.x[i], y = p.y[i];
      p.x[i] = c * x - s * y;
      p.y[i] = s * x + c * y;
    }
  const auto tw = dem::strip_twist(p, xr, yr, 0.0, 0.1, 10, 1e-3);
  for (unsigned int s = 0; s < 10; ++s)
    {
      ASSERT_GT(tw.n_particles[s], 10u);
      EXPECT_NEAR(tw.twist[s], k * tw.z[s], 1e-14);
    }
  for (const double g : dem::shear_strain_profile(tw, 0.02))
    EXPECT_NEAR(g, 0.02 * k, 1e-12);
}

// The strip twist is the least-squares rigid rotation: a tangential
// displacement d of a grain at radius r moves it by d r / sum r^2, so a
// slip of an inner grain (angle d / r, large) counts as its arc, not as its
// angle. Two grains, at 2 mm and 20 mm, rotated rigidly by theta; the inner
// one slips by a further d = 1 um (an unweighted mean would give
// theta + (d / r_in) / 2 = theta + 2.5e-4 rad).
TEST(SpecimenMeasurement, StripTwistIsTheLeastSquaresRigidRotation)
{
  const double theta = 1e-5, d = 1e-6, r_in = 2e-3, r_out = 20e-3;
  dem::ParticleArrays p;
  p.add(0, r_in * std::cos(theta + d / r_in), r_in * std::sin(theta + d / r_in),
        0.05, 1e-3, 1.0, 0);
  p.add(1, r_out * std::cos(theta), r_out * std::sin(theta), 0.05, 1e-3, 1.0,
        0);
  const std::vector<double> xr{r_in, r_out}, yr{0.0, 0.0};
  const auto tw = dem::strip_twist(p, xr, yr, 0.0, 0.1, 1, 1e-3);
  ASSERT_EQ(tw.n_particles[0], 2u);
  const double expected = theta + d * r_in / (r_in * r_in + r_out * r_out);
  EXPECT_NEAR(tw.twist[0], expected, 1e-12);
  // a grain inside r_min is left out
  const auto outer = dem::strip_twist(p, xr, yr, 0.0, 0.1, 1, 5e-3);
  ASSERT_EQ(outer.n_particles[0], 1u);
  EXPECT_NEAR(outer.twist[0], theta, 1e-12);
}

// Only the particles of the type asked for enter a strip (the soil, not the
// membrane spheres around it), their reference taken by id.
TEST(SpecimenMeasurement, StripTwistOfOneTypeIgnoresTheOthers)
{
  const double theta = 2e-5, r = 15e-3;
  dem::ParticleArrays start, now;
  start.add(7, r, 0.0, 0.05, 1e-3, 1.0, 0);
  start.add(3, 0.0, r, 0.05, 1e-3, 1.0, 1);
  now.add(3, -r * std::sin(5.0 * theta), r * std::cos(5.0 * theta), 0.05, 1e-3,
          1.0, 1);
  now.add(7, r * std::cos(theta), r * std::sin(theta), 0.05, 1e-3, 1.0, 0);
  std::vector<double> xr, yr, zr;
  dem::positions_by_id(start, xr, yr, zr);
  ASSERT_EQ(xr.size(), 8u);
  EXPECT_DOUBLE_EQ(xr[7], r);
  EXPECT_DOUBLE_EQ(yr[3], r);
  const auto soil = dem::strip_twist(now, xr, yr, 0.0, 0.1, 1, 1e-3, 0);
  ASSERT_EQ(soil.n_particles[0], 1u);
  EXPECT_NEAR(soil.twist[0], theta, 1e-12);
  const auto all = dem::strip_twist(now, xr, yr, 0.0, 0.1, 1, 1e-3);
  ASSERT_EQ(all.n_particles[0], 2u);
  EXPECT_NEAR(all.twist[0], 3.0 * theta, 1e-12);
}

// Lagrangian strips: a grain that has moved into the upper strip still
// counts in the strip it started in; by its current height it would not.
TEST(SpecimenMeasurement, LagrangianStripsKeepTheirGrains)
{
  const double theta = 3e-5, r = 15e-3;
  dem::ParticleArrays start, now;
  start.add(1, r, 0.0, 0.049, 1e-3, 1.0, 0); // lower strip [0, 0.05)
  start.add(2, 0.0, r, 0.07, 1e-3, 1.0, 0);  // upper strip, still
  now.add(1, r * std::cos(theta), r * std::sin(theta), 0.051, 1e-3, 1.0, 0);
  now.add(2, 0.0, r, 0.07, 1e-3, 1.0, 0);
  std::vector<double> xr, yr, zr;
  dem::positions_by_id(start, xr, yr, zr);
  EXPECT_DOUBLE_EQ(zr[1], 0.049);
  const auto lag = dem::strip_twist(now, xr, yr, 0.0, 0.1, 2, 1e-3, 0, zr);
  ASSERT_EQ(lag.n_particles[0], 1u);
  ASSERT_EQ(lag.n_particles[1], 1u);
  EXPECT_NEAR(lag.twist[0], theta, 1e-12);
  EXPECT_NEAR(lag.twist[1], 0.0, 1e-12);
  const auto eul = dem::strip_twist(now, xr, yr, 0.0, 0.1, 2, 1e-3, 0);
  ASSERT_EQ(eul.n_particles[0], 0u);
  ASSERT_EQ(eul.n_particles[1], 2u);
  EXPECT_NEAR(eul.twist[1], 0.5 * theta, 1e-12);
}

// The outlier cut: a strip of 200 grains turning rigidly by theta, their
// heights spread over the strip and their angles about theta spread by a
// linear twist within it, plus three rattlers that wandered by 0.05 rad
// (1 mm at r = 20 mm). Without the cut the rattlers dominate the mean;
// with 3 scaled MADs they, and only they, are left out and the strip's
// twist is the skeleton's (the weighted mean of a symmetric spread).
TEST(SpecimenMeasurement, OutlierCutLeavesOutOnlyTheRattlers)
{
  const double theta = 5e-6, spread = 1e-6;
  dem::ParticleArrays start, now;
  std::uint64_t id = 0;
  double w_sum = 0.0, w_theta = 0.0;
  for (unsigned int k = 0; k < 200; ++k, ++id)
    {
      const double r = 0.012 + 0.01 * (k % 10) / 9.0;
      const double a0 = 2.0 * M_PI * k / 200.0;
      const double z = 0.001 + 0.008 * ((k * 7) % 200) / 199.0;
      // twist linear in z within the strip, symmetric about theta
      const double a = a0 + theta + spread * (z - 0.005) / 0.004;
      start.add(id, r * std::cos(a0), r * std::sin(a0), z, 1e-3, 1.0, 0);
      now.add(id, r * std::cos(a), r * std::sin(a), z, 1e-3, 1.0, 0);
      w_sum += r * r;
      w_theta += r * r * (a - a0);
    }
  for (unsigned int k = 0; k < 3; ++k, ++id)
    {
      const double r = 0.02, a0 = 1.0 + k, a = a0 + (k == 1 ? -0.05 : 0.05);
      start.add(id, r * std::cos(a0), r * std::sin(a0), 0.005, 5e-4, 1.0, 0);
      now.add(id, r * std::cos(a), r * std::sin(a), 0.005, 5e-4, 1.0, 0);
    }
  std::vector<double> xr, yr, zr;
  dem::positions_by_id(start, xr, yr, zr);
  const auto all = dem::strip_twist(now, xr, yr, 0.0, 0.01, 1, 1e-3, 0, zr);
  const auto cut =
    dem::strip_twist(now, xr, yr, 0.0, 0.01, 1, 1e-3, 0, zr, 3.0);
  EXPECT_EQ(all.n_cut[0], 0u);
  EXPECT_EQ(all.n_particles[0], 203u);
  EXPECT_GT(std::abs(all.twist[0] - theta), 10.0 * theta);
  EXPECT_EQ(cut.n_cut[0], 3u);
  EXPECT_EQ(cut.n_particles[0], 200u);
  EXPECT_NEAR(cut.twist[0], w_theta / w_sum, 1e-12);
  EXPECT_NEAR(cut.twist[0], theta, 0.02 * theta);
  // beside the cut strip, the twist of every grain
  EXPECT_DOUBLE_EQ(cut.twist_all[0], all.twist[0]);
}

// Band torque and cumulative torque through a plane, on contacts with a
// known moment: (c x f)_z = 1 N m at r = 5 mm and 2 N m at r = 15 mm.
TEST(SpecimenMeasurement, BandAndCumulativeTorqueSumMomentsAtContactPoints)
{
  std::vector<dem::ContactRecord> c(3);
  // band particle 1 above (z = 0.09), soil particle 2 below: force on 1
  c[0] = {1,     2,   0.0,  200.0, 0.0, 0.005, 0.0, 0.085,
          0.005, 0.0, 0.09, 0.005, 0.0, 0.08,  0,   0};
  // soil 3 below, band 4 above, recorded as (3, 4): force on 4 is -f
  c[1] = {3,     4,   0.0,  -2.0 / 0.015, 0.0, 0.015, 0.0, 0.085,
          0.015, 0.0, 0.08, 0.015,        0.0, 0.09,  0,   0};
  // two band particles: internal, does not count
  c[2] = {1,     4,   5.0,  5.0,   0.0, 0.01, 0.0, 0.09,
          0.005, 0.0, 0.09, 0.015, 0.0, 0.09, 0,   0};
  const auto band = [](std::uint64_t id) { return id == 1 || id == 4; };
  EXPECT_NEAR(dem::band_torque(c, band), 1.0 + 2.0, 1e-12);
  const auto t = dem::cumulative_torque(c, 0.085, {0.01, 0.02, 0.025});
  EXPECT_NEAR(t[0], 1.0, 1e-12);
  EXPECT_NEAR(t[1], 3.0, 1e-12);
  EXPECT_NEAR(t[2], 3.0, 1e-12);
}

// The solver's filtered sweeps against the contact-list measurements: a
// lattice whose layers spin about the axis at different rates (the
// tangential dashpots give every layer-to-layer contact a moment), the
// bottom layer group 2, the top one group 1.
TEST(SpecimenMeasurement, SolverBandAndPlaneTorquesMatchTheContactList)
{
  auto m = test_support::glass(0.2, 0.5);
  auto prm = test_support::scenario(m);
  const double r = 1.5e-3, delta = 2e-6, d = 2 * r - delta;
  dem::ParticleArrays p;
  unsigned int id = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = 0; k < 5; ++k)
        {
          const double x = i * d, y = j * d,
                       w = 10.0 * (k + 1) * (k % 2 ? -1 : 1);
          p.add(id, x, y, k * d, r, m.density, 0);
          p.vx[id] = -w * y;
          p.vy[id] = w * x;
          ++id;
        }
  // group 1: the top layer, group 2: the bottom one (prescribed velocity,
  // so that the velocities above are kept)
  dem::DemParameters::MotionSpec top_band, bottom_band;
  top_band.motion.kind = bottom_band.motion.kind =
    dem::MotionGroup::Kind::fixed;
  top_band.id_max = bottom_band.id_max = 100000;
  top_band.z_min = 3.5 * d;
  bottom_band.z_max = 0.5 * d;
  prm.motion_groups = {top_band, bottom_band};
  const dem::DemSolver s(prm, &p);
  const auto contacts = s.contact_forces();
  auto in_group = [&](const std::uint16_t g) {
    return [&, g](const std::uint64_t i) {
      return s.particles().group[s.index_of(i)] == g;
    };
  };
  const double top = dem::band_torque(contacts, in_group(1));
  const double bottom = dem::band_torque(contacts, in_group(2));
  ASSERT_GT(std::abs(top), 1e-9);
  const auto both = dem::band_torques_z(s, {{1, 2}}, 0);
  EXPECT_NEAR(both[0], top, 1e-12 * std::abs(top));
  EXPECT_NEAR(both[1], bottom, 1e-12 * std::abs(bottom));
  EXPECT_NEAR(dem::band_torque_z(s, 1, 0), top, 1e-12 * std::abs(top));
  // (one material here: every member is soil, so the rigid-body torque of
  // band_torques_z is the band torque of the contact list)
  const std::vector<double> radii{0.004, 0.008, 0.02};
  const auto plane = dem::plane_torque_z(s, 2.5 * d, radii, 0);
  const auto list = dem::cumulative_torque(contacts, 2.5 * d, radii);
  for (std::size_t k = 0; k < radii.size(); ++k)
    EXPECT_NEAR(plane[k], list[k], 1e-12 * std::abs(list.back()));
  ASSERT_GT(std::abs(list.back()), 1e-9);
}

// A grain lost through the membrane slides on the frictionless base for
// ever: the rest test leaves out the free grains beyond the escape radius
// (dem/specimen/state.h) and counts them. Nine grains at rest near the axis
// and one at 0.4 m moving at 3 m/s: rms 0.95 m/s with it, 0 without; one
// escaped grain of ten, its id named. (A 640-grain screening specimen
// failed its build at 0.13 m/s rms for one such grain.)
TEST(SpecimenState, AnEscapedGrainIsLeftOutOfTheRestTest)
{
  auto m = test_support::glass(0.2, 0.2);
  auto prm = test_support::scenario(m);
  dem::ParticleArrays p;
  for (unsigned int k = 0; k < 9; ++k)
    p.add(k, 0.004 * (k % 3), 0.004 * (k / 3), 0.01, 1e-3, m.density, 0);
  p.add(9, 0.4, 0.0, 0.01, 1e-3, m.density, 0);
  p.vy[9] = 3.0;
  const dem::DemSolver s(prm, &p);
  EXPECT_NEAR(dem::rms_speed(s), 3.0 / std::sqrt(10.0), 1e-12);
  EXPECT_EQ(dem::rms_speed(s, 0.03), 0.0);
  const auto lost = dem::escaped_grains(s, 0.03);
  EXPECT_EQ(lost.count, 1u);
  EXPECT_EQ(lost.of, 10u);
  EXPECT_EQ(lost.first_id, 9u);
  EXPECT_EQ(dem::escaped_grains(s, 1.0).count, 0u);
}
