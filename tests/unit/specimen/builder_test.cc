// Wrapping of the membrane, tethers, load ramp, group selection and the
// stage assembly of the specimen driver, on configurations with known
// answers.
#include "common/errors.h"
#include "dem/dem_solver.h"
#include "dem/motion_group.h"
#include "dem/particle_arrays.h"
#include "dem/specimen/builder.h"
#include "dem/specimen/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;

// A membrane sphere (r = 0.5 mm) on the ray through a soil sphere
// (r_b = 1.5 mm at rho = 8 mm) stops where the centres are r + r_b apart;
// off the ray by s it stops at rho = sqrt((r + r_b)^2 - s^2) + 8 mm; with
// nothing in reach it moves by the limit.
TEST(SpecimenBuilder, WrapMembraneStopsAtFirstContact)
{
  dem::Centres m = {{{11e-3, 0, 0}}, {{0, 11e-3, 0}}, {{-11e-3, 0, 0}}};
  const dem::Centres soil = {{{8e-3, 0, 0}}, {{1e-3, 8e-3, 0}}};
  const std::vector<double> radii = {1.5e-3, 1.5e-3};
  const auto moved = dem::wrap_membrane(m, 0.5e-3, soil, radii, 1.5e-3);
  EXPECT_NEAR(moved[0], 1e-3, 1e-15);
  EXPECT_NEAR(m[0][0], 10e-3, 1e-15);
  EXPECT_NEAR(m[1][1], 8e-3 + std::sqrt(4e-6 - 1e-6), 1e-15);
  EXPECT_NEAR(m[1][0], 0.0, 1e-18); // radially only
  EXPECT_NEAR(moved[2], 1.5e-3, 1e-15);
  // a sphere already touching does not move, never outwards
  dem::Centres t = {{{10e-3, 0, 0}}};
  EXPECT_NEAR(dem::wrap_membrane(t, 0.5e-3, soil, radii, 1e-3)[0], 0.0, 1e-15);
}

// Tether with a reference radius: the reference is the initial position
// moved radially; the force is -k (x - x_ref) - c v - f_radial e_r.
TEST(SpecimenBuilder, TetherReferenceRadiusAndDrag)
{
  dem::ParticleArrays p;
  p.add(0, 0.024, 0.0, 0.01, 5e-4, 1000.0, 0);
  p.group[0] = 1;
  p.vx[0] = 0.2;
  dem::MotionGroup g;
  g.kind = dem::MotionGroup::Kind::tethered;
  g.tether_stiffness = 100.0;
  g.tether_damping = 0.01;
  g.radial_force = 0.1;
  g.tether_reference_radius = 0.0255;
  g.capture(p, 1);
  EXPECT_NEAR(g.x_ref[0], 0.0255, 1e-15);
  p.clear_forces();
  g.add_forces(p, {0}, 1e-7);
  // spring pulls out by k 1.5 mm = 0.15 N, drag -0.002 N, radial -0.1 N
  EXPECT_NEAR(p.fx[0], 0.15 - 0.002 - 0.1, 1e-12);
  EXPECT_NEAR(p.fy[0], 0.0, 1e-15);
  // without the radial part of the spring only drag and pressure act
  g.tether_radial = false;
  p.clear_forces();
  g.add_forces(p, {0}, 1e-7);
  EXPECT_NEAR(p.fx[0], -0.002 - 0.1, 1e-12);
}

// The inward force follows each member's reference direction, also when a
// reference or the axis is moved after a step (the unit vectors are kept
// between steps and must be recomputed then).
TEST(SpecimenBuilder, TetherRadialDirectionFollowsAMovedReference)
{
  dem::ParticleArrays p;
  p.add(0, 0.0255, 0.0, 0.01, 5e-4, 1000.0, 0);
  p.add(1, 0.0, 0.0255, 0.01, 5e-4, 1000.0, 0);
  p.group[0] = p.group[1] = 1;
  dem::MotionGroup g;
  g.kind = dem::MotionGroup::Kind::tethered;
  g.radial_force = 0.1;
  g.capture(p, 1);
  const std::vector<unsigned int> index{0, 1};
  p.clear_forces();
  g.add_forces(p, index, 1e-7);
  EXPECT_NEAR(p.fx[0], -0.1, 1e-15);
  EXPECT_NEAR(p.fy[1], -0.1, 1e-15);
  // member 0's reference (and the particle) moved to 45 degrees
  const double c = 0.0255 / std::sqrt(2.0);
  g.x_ref[0] = g.y_ref[0] = p.x[0] = p.y[0] = c;
  p.clear_forces();
  g.add_forces(p, index, 1e-7);
  EXPECT_NEAR(p.fx[0], -0.1 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(p.fy[0], -0.1 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(p.fy[1], -0.1, 1e-15);
  // the axis moved to member 1's side: member 1 is pushed the other way
  g.axis_y = 0.05;
  p.clear_forces();
  g.add_forces(p, index, 1e-7);
  EXPECT_NEAR(p.fx[1], 0.0, 1e-15);
  // spring: k (y_ref - y) = 0; pressure along -(y_ref - axis)/|.| = +y
  EXPECT_NEAR(p.fy[1], 0.1, 1e-15);
}

// The servo on the membrane force: with the outward contact force at half
// the target, one servo time doubles the radial force.
TEST(SpecimenBuilder, MembraneServo)
{
  dem::ParticleArrays p;
  p.add(0, 0.025, 0.0, 0.01, 5e-4, 1000.0, 0);
  p.group[0] = 1;
  dem::MotionGroup g;
  g.kind = dem::MotionGroup::Kind::tethered;
  g.tether_stiffness = 0.0;
  g.radial_force = 0.1;
  g.target_contact_force = 0.2;
  g.servo_time = 1e-3;
  g.capture(p, 1);
  p.clear_forces();
  p.fx[0] = 0.1; // the soil pushes the sphere outwards
  g.add_forces(p, {0}, 1e-3);
  EXPECT_NEAR(g.last_contact_force, 0.1, 1e-15);
  EXPECT_NEAR(g.servo_scale, 2.0, 1e-12);
  EXPECT_NEAR(p.fx[0], 0.1 - 0.2, 1e-12);
  // a tenth of the servo time moves a tenth of the way
  g.servo_scale = 1.0;
  p.clear_forces();
  p.fx[0] = 0.1;
  g.add_forces(p, {0}, 1e-4);
  EXPECT_NEAR(g.servo_scale, 1.1, 1e-12);
}

// The axial load of a rigid body rises linearly over the ramp time.
TEST(SpecimenBuilder, RigidBodyLoadRamp)
{
  dem::ParticleArrays p;
  p.add(0, 0.0, 0.0, 0.1, 1e-3, 1000.0, 0);
  p.group[0] = 1;
  dem::MotionGroup g;
  g.kind = dem::MotionGroup::Kind::rigid_body;
  g.applied_force = -10.0;
  g.force_ramp_time = 0.01;
  g.capture(p, 1);
  p.clear_forces();
  g.finish_step(p, {0}, 0.0, 1e-6, 0.0025, false);
  EXPECT_NEAR(g.body_force, -2.5, 1e-12);
  g.finish_step(p, {0}, 0.0, 1e-6, 0.02, false);
  EXPECT_NEAR(g.body_force, -10.0, 1e-12);
}

namespace
{
  dem::DemParameters small_base()
  {
    dem::DemParameters b;
    dem::Material glass;
    glass.name = "glass";
    glass.friction = 0.0;
    dem::Material wall = glass;
    wall.name = "wall";
    b.materials = {glass, wall};
    dem::DemParameters::PlaneSpec plane;
    plane.material = "wall";
    plane.wall.nz = 1.0;
    b.planes = {plane};
    dem::DemParameters::CylinderSpec cyl;
    cyl.wall.radius = 0.01;
    cyl.wall.z_max = 0.1;
    cyl.material = "wall";
    b.cylinders = {cyl};
    b.particle_source = dem::ParticleSource::csv;
    b.time_step = 3e-7;
    b.output_directory = "unused";
    return b;
  }

  dem::SpecimenParameters small_specimen()
  {
    dem::SpecimenParameters s;
    s.cap_outer_radius = 8.5e-3;
    s.cap_rings = 6;
    s.membrane_rings = 45;
    s.membrane_per_ring = 60;
    s.membrane_height = 0.045;
    s.seating.min_time = 0.01;
    return s;
  }

  // a column of soil spheres on the axis and around it, z = 2 ... 38 mm
  dem::ParticleArrays column()
  {
    dem::ParticleArrays p;
    std::uint64_t id = 0;
    for (int k = 0; k < 10; ++k)
      for (int j = 0; j < 4; ++j)
        {
          const double phi = M_PI / 2 * j;
          p.add(id++, 6e-3 * std::cos(phi), 6e-3 * std::sin(phi),
                2e-3 + 4e-3 * k, 1.75e-3, 2500.0, 0);
        }
    return p;
  }
} // namespace

// Stage assembly: the cap spheres follow the soil, the seating stage has
// the cap as a rigid body under the ramped load; gluing puts the cap and
// the soil above 0.9 H in the body, the soil below 0.1 H in the fixed
// base, with the test friction; phase 3 adds the membrane without the
// rigid wall, sealed to the body and the base by height.
TEST(SpecimenBuilder, StagesFromAColumn)
{
  const dem::SpecimenBuilder b(small_base(), small_specimen());
  const auto soil = column();
  const auto seat = b.stage(1, soil);
  const auto n_cap =
    dem::cap_clump(8.5e-3, 1e-3, 6, 3, 1e-3, 1.5e-3, 0.0).size();
  ASSERT_EQ(seat.initial.size(), soil.size() + n_cap);
  EXPECT_EQ(seat.parameters.materials.size(), 3u);
  ASSERT_EQ(seat.parameters.motion_groups.size(), 1u);
  const auto &cap = seat.parameters.motion_groups[0];
  EXPECT_EQ(cap.id_min, soil.size());
  EXPECT_NEAR(cap.motion.applied_force, -100e3 * M_PI * 1e-4, 1e-9);
  // cap mass from the density of its spheres
  double m_cap = 0.0;
  for (unsigned int i = soil.size(); i < seat.initial.size(); ++i)
    m_cap += seat.initial.mass[i];
  EXPECT_NEAR(m_cap, 0.5, 1e-9);
  const double h = b.cap_bottom(seat.initial);
  EXPECT_NEAR(h, 38e-3 + 1.75e-3 + 1e-4, 1e-12);

  const auto glue = b.stage(2, seat.initial);
  ASSERT_EQ(glue.parameters.motion_groups.size(), 2u);
  const auto &body = glue.parameters.motion_groups[0].member_ids;
  const auto &base = glue.parameters.motion_groups[1].member_ids;
  EXPECT_EQ(body.size(), n_cap + 4u); // the top layer z = 38 mm > 0.9 H
  EXPECT_EQ(base.size(), 4u);         // the bottom layer z = 2 mm < 0.1 H
  EXPECT_DOUBLE_EQ(glue.parameters.materials[0].friction, 0.2);

  dem::ParticleArrays glued = seat.initial;
  for (const auto id : body)
    glued.group[id] = 1;
  for (const auto id : base)
    glued.group[id] = 2;
  const auto conf = b.stage(3, glued);
  EXPECT_TRUE(conf.parameters.cylinders.empty());
  EXPECT_EQ(conf.initial.size(), glued.size() + 45u * 60u);
  ASSERT_EQ(conf.parameters.motion_groups.size(), 3u);
  const auto &g = conf.parameters.motion_groups;
  const std::size_t n_membrane = g[0].member_ids.size() - body.size() +
                                 g[1].member_ids.size() - base.size() +
                                 g[2].member_ids.size();
  EXPECT_EQ(n_membrane, 45u * 60u);
  EXPECT_EQ(g[2].motion.kind, dem::MotionGroup::Kind::tethered);
  EXPECT_NEAR(g[2].motion.radial_force,
              100e3 * 2 * M_PI * 10.0e-3 * 0.045 / 2700, 1e-12);
  // sealed rings ('membrane seal' = cap): every membrane sphere of the body
  // lies beside the cap, and spheres beside the glued band are tethered
  for (const auto id : g[0].member_ids)
    {
      if (id >= glued.size())
        {
          EXPECT_GT(conf.initial.z[id], h);
        }
    }
  unsigned int beside_band = 0;
  for (const auto id : g[2].member_ids)
    beside_band += conf.initial.z[id] > 0.9 * h && conf.initial.z[id] < h;
  EXPECT_GT(beside_band, 0u);
  // 'membrane seal' = band: the body takes them from the band limit less
  // the largest soil radius
  auto sb = small_specimen();
  sb.membrane_seal = dem::MembraneSeal::band;
  const dem::SpecimenBuilder bb(small_base(), sb);
  const auto conf_b = bb.stage(3, glued);
  for (const auto id : conf_b.parameters.motion_groups[2].member_ids)
    {
      EXPECT_LT(conf_b.initial.z[id], 0.9 * h - 1.75e-3 + 1e-12);
    }
}

// Bad combinations name the entry and its range.
TEST(SpecimenBuilder, RefusesBadInput)
{
  auto s = small_specimen();
  s.cap_outer_radius = 9.8e-3; // + d/2 reaches the mould
  try
    {
      dem::SpecimenBuilder b(small_base(), s);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("cap outer radius"),
                std::string::npos);
    }
  s = small_specimen();
  s.membrane_per_ring = 70; // 0.94 mm spacing < 1 mm spheres
  EXPECT_THROW(dem::SpecimenBuilder(small_base(), s), InputError);
  s = small_specimen();
  s.seating.min_time = 1e-3; // before the load ramp ends
  EXPECT_THROW(dem::SpecimenBuilder(small_base(), s), InputError);
  auto b = small_base();
  b.cylinders.clear();
  EXPECT_THROW(dem::SpecimenBuilder(b, small_specimen()), InputError);
  s = small_specimen();
  s.soil_material = "sand";
  EXPECT_THROW(dem::SpecimenBuilder(small_base(), s), InputError);
}
