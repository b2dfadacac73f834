// States outside the solver that its checkpoints carry (DemSolver::
// attach_state, CoupledBody::state; docs/theory/checkpoint.md): written at
// every checkpoint, read back by a solver that loads it, a coupled body's
// restored whether it is attached before or after the load; a checkpoint
// without them restores nothing.
#include "../../common/scenario.h"
#include "common/errors.h"
#include "dem/dem_solver.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

using namespace torshear;

namespace
{
  /** A body that only keeps numbers: the test reads what it was given. */
  class Ledger : public dem::CoupledBody
  {
  public:
    void first_half(double, double) override {}
    void add_forces(dem::ParticleArrays &, double) override {}
    void second_half(double) override {}
    double stored_energy() const override { return 0.0; }
    std::string name() const override { return "ledger"; }
    std::vector<double> state() const override { return numbers; }
    void set_state(const std::vector<double> &s) override { numbers = s; }
    std::vector<double> numbers;
  };

  dem::ParticleArrays one_bead()
  {
    dem::ParticleArrays p;
    p.add(0, 0.0, 0.0, 0.0, 1e-3, 2500.0, 0);
    return p;
  }
} // namespace

TEST(AttachedState, RoundTripThroughACheckpoint)
{
  const auto prm = test_support::scenario(test_support::glass(0.5, 0.3));
  const auto beads = one_bead();
  const std::string file = "attached_state_test.h5";
  {
    dem::DemSolver s(prm, &beads);
    std::vector<double> sums{1.5, -2.25, 7.0};
    s.attach_state("twist recorder", [&] { return sums; });
    auto body = std::make_shared<Ledger>();
    body->numbers = {0.125, 3.0};
    s.attach(body);
    s.step();
    sums[2] = 8.0; // read at the checkpoint, not at attach
    s.save_checkpoint(file);
  }
  // the body attached after the load
  dem::DemSolver late(prm, &beads);
  late.load_checkpoint(file);
  EXPECT_EQ(late.loaded_state("twist recorder"),
            (std::vector<double>{1.5, -2.25, 8.0}));
  EXPECT_TRUE(late.loaded_state("no such state").empty());
  auto after = std::make_shared<Ledger>();
  late.attach(after);
  EXPECT_EQ(after->numbers, (std::vector<double>{0.125, 3.0}));
  // ... and before it
  dem::DemSolver early(prm, &beads);
  auto before = std::make_shared<Ledger>();
  early.attach(before);
  early.load_checkpoint(file);
  EXPECT_EQ(before->numbers, (std::vector<double>{0.125, 3.0}));
  // a checkpoint without attached states restores nothing
  dem::DemSolver plain(prm, &beads);
  plain.save_checkpoint(file);
  dem::DemSolver again(prm, &beads);
  auto untouched = std::make_shared<Ledger>();
  untouched->numbers = {42.0};
  again.attach(untouched);
  again.load_checkpoint(file);
  EXPECT_EQ(untouched->numbers, (std::vector<double>{42.0}));
  EXPECT_TRUE(again.loaded_state("twist recorder").empty());
  std::remove(file.c_str());
}

TEST(AttachedState, ABadNameIsAnInputError)
{
  const auto prm = test_support::scenario(test_support::glass(0.5, 0.3));
  const auto beads = one_bead();
  dem::DemSolver s(prm, &beads);
  EXPECT_THROW(s.attach_state("a/b", [] { return std::vector<double>{}; }),
               InputError);
  EXPECT_THROW(s.attach_state("coupled body 0",
                              [] { return std::vector<double>{}; }),
               InputError);
}
