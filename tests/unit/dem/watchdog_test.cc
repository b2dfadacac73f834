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
