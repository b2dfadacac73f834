// Verlet list against brute force, and history carry-over across rebuilds.
#include "../../common/scenario.h"
#include "dem/cell_grid.h"
#include "dem/dem_solver.h"
#include "dem/neighbor_list.h"
#include "dem/particle_insertion.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

using namespace torshear;

namespace
{
  std::set<std::pair<std::uint64_t, std::uint64_t>>
  listed_pairs(const dem::DemSolver &s)
  {
    std::set<std::pair<std::uint64_t, std::uint64_t>> out;
    const auto &p = s.particles();
    const auto &nl = s.neighbors();
    for (unsigned int i = 0; i < p.size(); ++i)
      for (auto k = nl.first[i]; k < nl.first[i + 1]; ++k)
        {
          const auto a = p.id[i], b = p.id[nl.partner[k]];
          out.insert({std::min(a, b), std::max(a, b)});
        }
    return out;
  }

  dem::DemParameters dense_box()
  {
    auto prm = test_support::scenario(test_support::glass(0.5, 0.5));
    prm.insertion.n_particles = 400;
    prm.insertion.radius_min = 1.0e-3;
    prm.insertion.radius_max = 2.0e-3;
    prm.insertion.box_min = {{0.0, 0.0, 0.0}};
    prm.insertion.box_max = {{0.03, 0.03, 0.03}};
    prm.skin = 3.0e-4;
    return prm;
  }
} // namespace

TEST(NeighborList, MatchesBruteForceSearch)
{
  dem::DemSolver s(dense_box());
  const auto &p = s.particles();
  std::set<std::pair<std::uint64_t, std::uint64_t>> brute;
  for (unsigned int i = 0; i < p.size(); ++i)
    for (unsigned int j = i + 1; j < p.size(); ++j)
      {
        const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j],
                     dz = p.z[i] - p.z[j];
        const double cut = p.radius[i] + p.radius[j] + s.neighbors().skin;
        if (dx * dx + dy * dy + dz * dz < cut * cut)
          brute.insert(
            {std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])});
      }
  EXPECT_FALSE(brute.empty());
  EXPECT_EQ(listed_pairs(s), brute);
}

TEST(NeighborList, RowsAreSortedAndHalf)
{
  dem::DemSolver s(dense_box());
  const auto &nl = s.neighbors();
  for (unsigned int i = 0; i + 1 < nl.first.size(); ++i)
    for (auto k = nl.first[i]; k < nl.first[i + 1]; ++k)
      {
        EXPECT_GT(nl.partner[k], i);
        if (k + 1 < nl.first[i + 1])
          {
            EXPECT_LT(nl.partner[k], nl.partner[k + 1]);
          }
      }
}

// A contact's history survives a rebuild in which the particles change
// places in memory (as the solver's cell sort does), keeping the sign of the
// pair's i -> j orientation; a pair that left the list is dropped.
TEST(NeighborList, HistoryIsCarriedOverAcrossRebuildsWithReordering)
{
  dem::ParticleArrays p;
  const double r = 1.0e-3;
  p.add(0, 0.0, 0.0, 0.0, r, 2500.0, 0);
  p.add(1, 0.0, 0.0, 1.9e-3, r, 2500.0, 0);
  p.add(2, 0.1, 0.0, 0.0, r, 2500.0, 0); // far away: no pair
  const double cell = 2.0 * r + 1.0e-4;
  dem::CellGrid grid;
  grid.bin(p, p.size(), cell);
  p.reorder(grid.order());
  dem::NeighborList nl;
  nl.skin = 1.0e-4;
  nl.rebuild(p, grid, {0, 1, 2});
  ASSERT_EQ(nl.n_pairs(), 1u);
  // history of the pair as seen from the particle of its row
  auto seen_from_id0 = [&]() {
    for (unsigned int i = 0; i < p.size(); ++i)
      for (auto k = nl.first[i]; k < nl.first[i + 1]; ++k)
        return (p.id[i] == 0 ? 1.0 : -1.0) * nl.spring_x[k];
    return 0.0;
  };
  for (unsigned int i = 0; i < p.size(); ++i)
    for (auto k = nl.first[i]; k < nl.first[i + 1]; ++k)
      nl.spring_x[k] = p.id[i] == 0 ? 3.0e-9 : -3.0e-9;
  ASSERT_EQ(seen_from_id0(), 3.0e-9);

  for (const std::vector<unsigned int> &swap :
       {std::vector<unsigned int>{1, 0, 2}, std::vector<unsigned int>{2, 1, 0}})
    {
      p.reorder(swap); // new k holds old swap[k]
      std::vector<unsigned int> map(3);
      for (unsigned int k = 0; k < 3; ++k)
        map[swap[k]] = k;
      // then the cell sort of the solver
      grid.bin(p, p.size(), cell);
      const auto order = grid.order();
      p.reorder(order);
      std::vector<unsigned int> sorted(3), composite(3);
      for (unsigned int k = 0; k < 3; ++k)
        sorted[order[k]] = k;
      for (unsigned int k = 0; k < 3; ++k)
        composite[k] = sorted[map[k]];
      nl.rebuild(p, grid, composite);
      EXPECT_EQ(seen_from_id0(), 3.0e-9);
    }
  // separate the pair beyond the skin: the history is dropped
  for (unsigned int i = 0; i < p.size(); ++i)
    if (p.id[i] == 1)
      p.z[i] = 0.05;
  grid.bin(p, p.size(), cell);
  const auto order = grid.order();
  p.reorder(order);
  std::vector<unsigned int> sorted(3);
  for (unsigned int k = 0; k < 3; ++k)
    sorted[order[k]] = k;
  nl.rebuild(p, grid, sorted);
  EXPECT_EQ(nl.n_pairs(), 0u);
}

// Run with a list rebuilt every step against the default (rebuilt on skin):
// same physics to round-off.
TEST(NeighborList, FrequentRebuildsGiveTheSameTrajectories)
{
  auto prm = dense_box();
  prm.gravity = {{0.0, 0.0, -9.81}};
  test_support::add_plane(prm, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
  auto small_skin = prm;
  small_skin.skin = 1.0e-9;
  dem::DemSolver a(prm), b(small_skin);
  a.run_steps(3000);
  b.run_steps(3000);
  EXPECT_GT(b.neighbors().n_builds, a.neighbors().n_builds + 100);
  double worst = 0.0;
  for (std::uint64_t id = 0; id < a.particles().size(); ++id)
    {
      const unsigned int i = a.index_of(id), j = b.index_of(id);
      worst =
        std::max(worst, std::abs(a.particles().z[i] - b.particles().z[j]));
    }
  EXPECT_LT(worst, 1.0e-12); // [m], rounding of the summation order only
}
