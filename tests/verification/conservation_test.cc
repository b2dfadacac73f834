// Conservation laws and closed-form motions of the DEM core
// (docs/verification/dem_core.md).
#include "../common/case_loader.h"
#include "../common/scenario.h"
#include "common/errors.h"
#include "dem/dem_snapshot.h"
#include "dem/dem_solver.h"
#include "dem/particle_insertion.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace torshear;
using test_support::close;

// Restitution 1, no friction: Hertz forces are conservative and velocity
// Verlet is symplectic, so the total energy only oscillates at O(dt^2).
// Criterion of the issue: relative drift < 1e-4 over 1e5 steps; checked as
// the largest deviation from the initial energy, sampled every 1000 steps.
// Case: examples/verification/energy_box.prm. The pre-compressed lattice
// breathes coherently against the walls; Verlet's O(dt^2) energy error peaks
// (measured, no secular drift) at 3.7e-4 (0.1 x Rayleigh), 2.3e-4 (0.05),
// 5.8e-5 (0.025, the case's time step).
TEST(Conservation, EnergyOfDenseElasticBoxDriftsLessThan1e4)
{
  dem::DemSolver s(
    test_support::load_case("examples/verification/energy_box.prm"));
  const double e0 = s.energies().total();
  ASSERT_GT(s.energies().elastic, 0.1 * e0); // dense: many loaded contacts
  double worst = 0.0;
  for (unsigned int block = 0; block < 100; ++block)
    {
      s.run_steps(1000);
      worst = std::max(worst, std::abs(s.energies().total() - e0) / e0);
    }
  std::cout << "energy: worst relative deviation over 1e5 steps " << worst
            << ", contacts " << s.last_tally().n_contacts << "\n";
  EXPECT_LT(worst, 1.0e-4);
}

// Free, frictional, damped collisions: pair forces act at one common contact
// point, so the total angular momentum about the origin is conserved to
// round-off (criterion 1e-10 relative to sum |L_i|).
TEST(Conservation, AngularMomentumInFreeCollisions)
{
  // Case: examples/verification/angular_momentum.prm
  dem::DemSolver s(
    test_support::load_case("examples/verification/angular_momentum.prm"));
  auto momentum = [&](double &scale) {
    const auto &q = s.particles();
    double l[3] = {0, 0, 0};
    scale = 0.0;
    for (unsigned int i = 0; i < q.size(); ++i)
      {
        const double c[3] = {q.y[i] * q.vz[i] - q.z[i] * q.vy[i],
                             q.z[i] * q.vx[i] - q.x[i] * q.vz[i],
                             q.x[i] * q.vy[i] - q.y[i] * q.vx[i]};
        const double w[3] = {q.wx[i], q.wy[i], q.wz[i]};
        for (int d = 0; d < 3; ++d)
          {
            l[d] += q.mass[i] * c[d] + q.inertia[i] * w[d];
            scale += std::abs(q.mass[i] * c[d]) + std::abs(q.inertia[i] * w[d]);
          }
      }
    return std::array<double, 3>{{l[0], l[1], l[2]}};
  };
  double scale0;
  const auto l0 = momentum(scale0);
  s.run_steps(20000);
  double scale1;
  const auto l1 = momentum(scale1);
  EXPECT_GT(s.energies().dissipated, 0.0); // collisions did happen
  for (int d = 0; d < 3; ++d)
    EXPECT_LT(std::abs(l1[d] - l0[d]) / scale0, 1.0e-10) << "component " << d;
}

// Constant force: velocity Verlet is exact, z = z0 + v0 t - g t^2 / 2, up
// to the round-off of 2e5 additions (1e-10 relative).
TEST(Motion, FreeFallIsExact)
{
  auto prm = test_support::scenario(test_support::glass(0.2, 0.2));
  prm.gravity = {{0.0, 0.0, -9.81}};
  dem::ParticleArrays p;
  p.add(0, 0.0, 0.0, 1.0, 1.0e-3, 2500.0, 0);
  p.vz[0] = 2.0;
  dem::DemSolver s(prm, &p);
  s.run_steps(100000);
  const double t = s.time();
  EXPECT_TRUE(
    close(s.particles().z[0], 1.0 + 2.0 * t - 0.5 * 9.81 * t * t, 1e-10));
  EXPECT_TRUE(close(s.particles().vz[0], 2.0 - 9.81 * t, 1e-10));
}

namespace
{
  /** A sphere of radius R resting on the plane z = 0 at its static overlap. */
  dem::DemSolver sphere_on_plane(dem::DemParameters prm, const double vx,
                                 const double wy, const double radius)
  {
    prm.gravity = {{0.0, 0.0, -9.81}};
    test_support::add_plane(prm, 0, 0, 0, 0, 0, 1);
    const auto &m = prm.materials[0];
    const double e_star =
      m.young_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    const double mass = 4.0 / 3.0 * M_PI * std::pow(radius, 3) * m.density;
    const double delta =
      std::pow(mass * 9.81 / (4.0 / 3.0 * e_star * std::sqrt(radius)),
               2.0 / 3.0);
    dem::ParticleArrays p;
    p.add(0, 0.0, 0.0, radius - delta, radius, m.density, 0);
    p.vx[0] = vx;
    p.wy[0] = wy;
    return dem::DemSolver(prm, &p);
  }
} // namespace

// A sliding sphere ends up rolling at 5/7 of its initial speed (rigid-body
// result for a solid sphere, independent of mu); tolerance 0.5 %.
TEST(Motion, SlidingSphereRollsAtFiveSeventhsOfItsSpeed)
{
  const double v0 = 1.0, mu = 0.3;
  dem::DemSolver s =
    sphere_on_plane(test_support::scenario(test_support::glass(0.2, mu)), v0,
                    0.0, 5.0e-3);
  const double t_slide = 2.0 * v0 / (7.0 * mu * 9.81);
  s.run_steps(static_cast<unsigned long>(2.5 * t_slide / s.time_step()));
  const auto &p = s.particles();
  EXPECT_TRUE(close(p.vx[0], 5.0 / 7.0 * v0, 0.005)) << p.vx[0];
  EXPECT_TRUE(close(p.radius[0] * p.wy[0], 5.0 / 7.0 * v0, 0.005));
}

// EPSD rolling resistance: a rolling sphere decelerates at
// a = (5/7) mu_r g (moment mu_r R m g about the contact, inertia 7/5 m R^2);
// the slope of v(t) is checked to 2 %.
TEST(Motion, RollingResistanceDeceleratesAtFiveSeventhsMuRG)
{
  const double v0 = 0.1, mu_r = 0.05, r = 5.0e-3;
  auto prm = test_support::scenario(test_support::glass(0.5, 0.5, mu_r));
  prm.law.rolling = "epsd";
  dem::DemSolver s = sphere_on_plane(prm, v0, v0 / r, r);
  s.run_steps(static_cast<unsigned long>(0.05 / s.time_step()));
  const double t1 = s.time(), v1 = s.particles().vx[0];
  s.run_steps(static_cast<unsigned long>(0.15 / s.time_step()));
  const double t2 = s.time(), v2 = s.particles().vx[0];
  const double a = (v1 - v2) / (t2 - t1);
  EXPECT_TRUE(close(a, 5.0 / 7.0 * mu_r * 9.81, 0.02)) << a;
}

// Same input and seed: bitwise identical trajectories run to run, serial and
// with two threads (fixed per-thread accumulation order).
TEST(Determinism, SameInputGivesBitwiseIdenticalResults)
{
  auto run = [](const unsigned int threads) {
    auto prm = test_support::load_case("examples/settling_column_g1.prm");
    prm.n_threads = threads;
    prm.insertion.n_particles = 300;
    dem::DemSolver s(prm);
    s.run_steps(4000);
    std::vector<double> z(s.particles().size());
    for (std::uint64_t id = 0; id < z.size(); ++id)
      z[id] =
        s.particles().z[s.index_of(id)] + s.particles().wx[s.index_of(id)];
    return z;
  };
  EXPECT_EQ(run(1), run(1));
  EXPECT_EQ(run(2), run(2));
}

// Checkpoint after 1500 of 3000 steps of a frictional, damped settling run
// (with neighbour-list rebuilds and wall contacts), restore into a fresh
// solver and continue: bitwise identical to the uninterrupted run.
TEST(Checkpoint, RestartIsBitwiseIdentical)
{
  auto prm = test_support::load_case("examples/settling_column_g1.prm");
  prm.insertion.n_particles = 300;
  prm.insertion.cylinder_z_max = 0.04;
  prm.n_threads = 1;
  prm.law.tangential = "mindlin";
  prm.materials[0].friction = 0.3;
  prm.insertion.velocity = {{0.0, 0.0, -1.0}}; // rebuilds and impacts
  const std::string file =
    (std::filesystem::temp_directory_path() / "torshear_checkpoint_test.h5")
      .string();
  dem::DemSolver a(prm);
  a.run_steps(1500);
  a.save_checkpoint(file);
  a.run_steps(1500);
  dem::DemSolver b(prm);
  b.load_checkpoint(file);
  EXPECT_EQ(b.n_steps(), 1500u);
  b.run_steps(1500);
  EXPECT_GT(a.neighbors().n_builds, 1u);
  EXPECT_EQ(a.time(), b.time());
  for (std::uint64_t id = 0; id < a.particles().size(); ++id)
    {
      const unsigned int i = a.index_of(id), j = b.index_of(id);
      ASSERT_EQ(a.particles().x[i], b.particles().x[j]) << "particle " << id;
      ASSERT_EQ(a.particles().z[i], b.particles().z[j]);
      ASSERT_EQ(a.particles().wy[i], b.particles().wy[j]);
    }
  EXPECT_EQ(a.energies().dissipated, b.energies().dissipated);
  std::filesystem::remove(file);
  // a checkpoint that does not match the run is refused
  auto other = prm;
  other.time_step = 0.5 * a.time_step();
  dem::DemSolver c(other);
  a.save_checkpoint(file);
  EXPECT_THROW(c.load_checkpoint(file), InputError);
  std::filesystem::remove(file);
  EXPECT_THROW(c.load_checkpoint(file), InputError); // missing file
}

// Snapshots: the HDF5 file holds the particle fields (sorted by id) with
// units, the contact network, and the XDMF index names every snapshot.
TEST(Snapshot, HdfFieldsAndXdmfIndexAreWritten)
{
  auto prm = test_support::load_case("examples/settling_column_g1.prm");
  prm.insertion.n_particles = 200;
  prm.insertion.cylinder_z_max = 0.03;
  prm.n_threads = 1; // ctest runs tests side by side
  dem::DemSolver s(prm);
  s.run_steps(3000);
  const auto dir =
    std::filesystem::temp_directory_path() / "torshear_snapshot_test";
  std::filesystem::create_directories(dir);
  dem::DemSnapshot snap(dir.string());
  snap.write(s);
  snap.write(s);
  dealii::HDF5::File f((dir / "snapshot_00001.h5").string(),
                       dealii::HDF5::File::FileAccessMode::open);
  auto g = f.open_group("particles");
  const auto pos = g.open_dataset("position").read<std::vector<double>>();
  ASSERT_EQ(pos.size(), 3u * 200);
  EXPECT_EQ(pos[3 * 7 + 2], s.particles().z[s.index_of(7)]);
  EXPECT_EQ(g.open_dataset("position").get_attribute<std::string>("units"),
            "m");
  EXPECT_EQ(f.get_attribute<double>("time"), s.time());
  std::ifstream xmf(dir / "snapshots.xmf");
  const std::string text((std::istreambuf_iterator<char>(xmf)),
                         std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("snapshot_00000.h5:/particles/position"),
            std::string::npos);
  EXPECT_NE(text.find("snapshot_00001.h5:/particles/position"),
            std::string::npos);
  EXPECT_EQ(std::filesystem::exists(dir / "snapshot_00001.h5.tmp"), false);
  std::filesystem::remove_all(dir);
}

namespace
{
  /** Four spheres far apart forming one group of the given kind. */
  dem::DemSolver group_of_four(dem::MotionGroup motion, const bool gravity)
  {
    auto prm = test_support::scenario(test_support::glass(0.2, 0.2));
    if (gravity)
      prm.gravity = {{0.0, 0.0, -9.81}};
    dem::DemParameters::MotionSpec spec;
    spec.motion = motion;
    spec.id_min = 0;
    spec.id_max = 3;
    prm.motion_groups = {spec};
    dem::ParticleArrays p;
    const double xy[4][2] = {{0.02, 0.0},
                             {0.0, 0.02},
                             {-0.02, 0.0},
                             {0.0, -0.01}};
    for (unsigned int k = 0; k < 4; ++k)
      p.add(k, xy[k][0], xy[k][1], 0.1, 1.5e-3, 2500.0, 0);
    return dem::DemSolver(prm, &p);
  }
} // namespace

// A rigid body under gravity and an axial load: z(t) = (g + F/M) t^2 / 2,
// exact for velocity Verlet (constant force) up to round-off; with a free
// rotation under a torque: theta = T t^2 / (2 I), I = sum m r^2 + I_p.
TEST(RigidBody, TranslatesAndRotatesUnderConstantLoads)
{
  dem::MotionGroup m;
  m.kind = dem::MotionGroup::Kind::rigid_body;
  m.translation_free = true;
  m.rotation_free = true;
  m.applied_force = -0.01;
  m.applied_torque = 2e-5;
  dem::DemSolver s = group_of_four(m, true);
  s.run_steps(20000);
  const auto &p = s.particles();
  double mass = 0, inertia = 0;
  for (unsigned int i = 0; i < 4; ++i)
    {
      mass += p.mass[i];
      inertia += p.mass[i] * (p.x[i] * p.x[i] + p.y[i] * p.y[i]) + p.inertia[i];
    }
  const double t = s.time();
  const double dz = 0.5 * (-9.81 + m.applied_force / mass) * t * t;
  const auto state = s.motion_groups()[0].body_state();
  EXPECT_NEAR(state[0], dz, 1e-9 * std::abs(dz));
  EXPECT_NEAR(state[2], 0.5 * m.applied_torque / inertia * t * t,
              1e-9 * 0.5 * m.applied_torque / inertia * t * t);
  // the members follow the body
  EXPECT_NEAR(p.z[s.index_of(0)], 0.1 + dz, 1e-12);
  EXPECT_NEAR(std::atan2(p.y[s.index_of(0)], p.x[s.index_of(0)]), state[2],
              1e-12);
}

// A body turned through an elastic cap (drive_stiffness K, the drive held
// at 0) released from rest under a torque T: theta = (T / K)(1 - cos w t),
// w^2 = K / I, so 2 T / K at half a period; the twist is measured at the
// drive (0), not at the body.
TEST(RigidBody, ElasticDriveGivesTheHarmonicResponse)
{
  dem::MotionGroup m;
  m.kind = dem::MotionGroup::Kind::rigid_body;
  m.translation_free = false;
  m.rotation_free = false;
  m.drive_stiffness = 1e-2;
  m.applied_torque = 2e-5;
  dem::DemSolver s = group_of_four(m, false);
  const auto &p = s.particles();
  double inertia = 0;
  for (unsigned int i = 0; i < 4; ++i)
    inertia += p.mass[i] * (p.x[i] * p.x[i] + p.y[i] * p.y[i]) + p.inertia[i];
  const double half_period = M_PI * std::sqrt(inertia / m.drive_stiffness);
  s.run_steps(
    static_cast<unsigned long>(std::round(half_period / s.time_step())));
  const double peak = 2.0 * m.applied_torque / m.drive_stiffness;
  const auto &g = s.motion_groups()[0];
  EXPECT_NEAR(g.body_angle, peak, 1e-3 * peak);
  EXPECT_NEAR(std::atan2(p.y[s.index_of(0)], p.x[s.index_of(0)]), g.body_angle,
              1e-12);
  EXPECT_EQ(g.measured_angle(s.time()), 0.0);
}

// A tethered particle released from rest under an inward force f oscillates
// about x0 - f/k: the largest inward displacement is 2 f/k at t = pi/omega.
TEST(Tethers, SpringAndRadialForceGiveTheHarmonicResponse)
{
  dem::MotionGroup m;
  m.kind = dem::MotionGroup::Kind::tethered;
  m.tether_stiffness = 100.0;
  m.radial_force = 1e-3;
  dem::DemSolver s = group_of_four(m, false);
  const unsigned int i0 = s.index_of(0);
  const double mass = s.particles().mass[i0];
  const double half_period = M_PI * std::sqrt(mass / m.tether_stiffness);
  s.run_steps(
    static_cast<unsigned long>(std::round(half_period / s.time_step())));
  const double x = s.particles().x[s.index_of(0)];
  EXPECT_NEAR(0.02 - x, 2.0 * m.radial_force / m.tether_stiffness,
              1e-3 * 2.0 * m.radial_force / m.tether_stiffness);
}
