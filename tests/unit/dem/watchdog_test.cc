#include "../../common/scenario.h"
#include "common/errors.h"
#include "dem/dem_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace torshear;

namespace
{
  /** The message of the PhysicsError of one step, or "" if none. */
  std::string step_error(dem::DemSolver &s)
  {
    try
      {
        s.step();
      }
    catch (const PhysicsError &e)
      {
        return e.what();
      }
    return "";
  }

  dem::ParticleArrays two_beads()
  {
    dem::ParticleArrays p;
    p.add(0, 0.0, 0.0, 0.0, 1e-3, 2500.0, 0);
    p.add(1, 0.01, 0.0, 0.0, 1e-3, 2500.0, 0);
    return p;
  }
} // namespace

// A non-finite velocity stops the step naming the particle, the time, the
// step and the likely cause (the state is otherwise fine: no contact).
TEST(Watchdog, NonFiniteVelocity)
{
  auto prm = test_support::scenario(test_support::glass(0.5, 0.3));
  prm.time_step = 1e-7;
  const auto beads = two_beads();
  dem::DemSolver s(prm, &beads);
  EXPECT_EQ(step_error(s), "");
  s.particles().vx[s.index_of(1)] = std::nan("");
  const std::string m = step_error(s);
  EXPECT_NE(m.find("non-finite position, velocity or force of particle 1"),
            std::string::npos)
    << m;
  EXPECT_NE(m.find("(step 2)"), std::string::npos) << m;
  EXPECT_NE(m.find("Likely cause"), std::string::npos) << m;
}

// A bead driven out of the watchdog's box is named with its position.
TEST(Watchdog, LeavingTheDomain)
{
  auto prm = test_support::scenario(test_support::glass(0.5, 0.3));
  prm.time_step = 1e-7;
  prm.domain_max = {{0.0105, 1.0, 1.0}};
  const auto beads = two_beads();
  dem::DemSolver s(prm, &beads);
  s.particles().vx[s.index_of(1)] = 1000.0; // 0.1 mm per step
  std::string m;
  for (int k = 0; k < 10 && m.empty(); ++k)
    m = step_error(s);
  EXPECT_NE(m.find("particle 1 at (0.0106, 0, 0) m"), std::string::npos) << m;
  EXPECT_NE(m.find("left the domain [-100, 0.0105]"), std::string::npos) << m;
  EXPECT_NE(m.find("(step 6)"), std::string::npos) << m;
}

namespace
{
  /**
   * One free bead whose velocity the test doubles after every step: energy
   * from nothing, as an unstable step creates it (the time step itself is
   * held below 0.3 x Rayleigh by the input check, so the test plays the
   * instability). Returns the first PhysicsError's message, or "".
   */
  std::string amplified_bead(const double wall_speed, const int max_steps)
  {
    auto prm = test_support::scenario(test_support::glass(0.9, 0.0));
    test_support::add_plane(prm, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0); // far below
    prm.planes[0].wall.vx = wall_speed; // sliding in its own plane
    prm.time_step = 1e-7;
    prm.energy_window = 1e-6; // a reading every 10 steps
    dem::ParticleArrays p;
    p.add(7, 0.0, 0.0, 0.0, 1e-3, 2500.0, 0);
    dem::DemSolver s(prm, &p);
    s.particles().vx[0] = 1e-3;
    std::string m;
    for (int k = 0; k < max_steps && m.empty(); ++k)
      {
        m = step_error(s);
        s.particles().vx[0] *= 2.0;
      }
    return m;
  }
} // namespace

// Kinetic energy growing 4^10 times between two readings with nothing to
// drive it stops the run at the second reading, naming the bead, both
// energies and the likely cause.
TEST(Watchdog, KineticEnergyFromNothing)
{
  const std::string m = amplified_bead(0.0, 30);
  EXPECT_NE(m.find("watchdog: kinetic energy grew from"), std::string::npos)
    << m;
  EXPECT_NE(m.find("while nothing drove the particles"), std::string::npos)
    << m;
  EXPECT_NE(m.find("fastest: particle 7"), std::string::npos) << m;
  EXPECT_NE(m.find("(step 1"), std::string::npos) << m; // step 11 or 12
  EXPECT_NE(m.find("time step fraction"), std::string::npos) << m;
}

// The same growth while a wall moves (something drives the particles): the
// energy watchdog stays idle.
TEST(Watchdog, KineticEnergyIdleWhileDriven)
{
  EXPECT_EQ(amplified_bead(1e-9, 30), "");
}

// A bead falling from rest gains kinetic energy by far more than the factor
// between readings, but from gravity (the total is conserved): no stop.
TEST(Watchdog, FallingBeadIsNoInstability)
{
  auto prm = test_support::scenario(test_support::glass(0.5, 0.3));
  prm.gravity = {{0.0, 0.0, -9.81}};
  prm.time_step = 1e-7;
  prm.energy_window = 1e-6;
  dem::ParticleArrays p;
  p.add(3, 0.0, 0.0, 0.05, 1e-3, 2500.0, 0);
  dem::DemSolver s(prm, &p);
  std::string m;
  for (int k = 0; k < 2000 && m.empty(); ++k)
    m = step_error(s);
  EXPECT_EQ(m, "");
  // 0.5 m (g t)^2 at t = 2e-4 s: 1.0e-5 kg x 1.9e-6 m^2/s^2 = 2e-11 J, that
  // is 1e4 times the first reading's 0.5 m (g dt)^2
  EXPECT_NEAR(s.energies().kinetic_translational,
              0.5 * 4.0 / 3.0 * M_PI * 1e-9 * 2500.0 * std::pow(9.81 * 2e-4, 2),
              1e-6 * s.energies().kinetic_translational);
}
