// Force partitions: the blocks are OpenMP's static split, and a run's
// numbers do not depend on how many threads run the blocks.
#include "../../common/scenario.h"
#include "dem/dem_solver.h"
#include "dem/index_partition.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

using namespace torshear;

TEST(IndexPartition, BlocksCoverTheRangeInOrder)
{
  for (const unsigned int n : {0u, 1u, 2u, 7u, 100u, 1001u})
    for (const unsigned int parts : {1u, 2u, 3u, 4u, 7u})
      {
        unsigned int next = 0;
        for (unsigned int k = 0; k < parts; ++k)
          {
            const dem::IndexRange r = dem::partition_range(n, parts, k);
            EXPECT_EQ(r.begin, next) << "n " << n << " parts " << parts;
            const unsigned int size = r.end - r.begin;
            EXPECT_TRUE(size == n / parts || size == n / parts + 1);
            // the longer blocks come first
            EXPECT_EQ(size, n / parts + (k < n % parts ? 1u : 0u));
            next = r.end;
          }
        EXPECT_EQ(next, n) << "n " << n << " parts " << parts;
      }
}

// The split is the one of `omp for schedule(static)` with as many threads as
// blocks, so that partitions = threads reproduces the runs made before the
// partitions existed (the carried G2 state, the documented G1 runs).
TEST(IndexPartition, IsTheSplitOfOpenMPStaticSchedule)
{
  omp_set_dynamic(0);
  for (const unsigned int n : {1u, 5u, 64u, 1001u})
    for (const int threads : {1, 2, 3, 4})
      {
        std::vector<int> owner(n, -1);
        int team = 0;
#pragma omp parallel num_threads(threads)
        {
#pragma omp single
          team = omp_get_num_threads();
#pragma omp for schedule(static)
          for (unsigned int i = 0; i < n; ++i)
            owner[i] = omp_get_thread_num();
        }
        if (team != threads)
          GTEST_SKIP() << "the OpenMP runtime gave " << team << " threads";
        for (int k = 0; k < threads; ++k)
          {
            const dem::IndexRange r =
              dem::partition_range(n, static_cast<unsigned int>(threads),
                                   static_cast<unsigned int>(k));
            for (unsigned int i = 0; i < n; ++i)
              EXPECT_EQ(owner[i] == k, i >= r.begin && i < r.end)
                << "n " << n << " threads " << threads << " i " << i;
          }
      }
}

namespace
{
  /** @brief A bed falling onto a floor inside a cylinder: pair, plane and
   * cylinder contacts with friction, 60000 steps (16 ms). */
  dem::DemSolver settle(const unsigned int threads, const unsigned int parts)
  {
    auto prm = test_support::scenario(test_support::glass(0.5, 0.5));
    prm.gravity = {{0.0, 0.0, -9.81}};
    prm.n_threads = threads;
    prm.n_force_partitions = parts;
    prm.insertion.n_particles = 400;
    prm.insertion.radius_min = 1.0e-3;
    prm.insertion.radius_max = 1.6e-3;
    prm.insertion.region = dem::InsertionRegion::cylinder;
    prm.insertion.cylinder_radius = 0.012;
    prm.insertion.cylinder_z_min = 0.0;
    prm.insertion.cylinder_z_max = 0.03;
    prm.insertion.velocity = {{0.05, 0.0, -1.0}};
    prm.time_step_fraction = 0.25;
    test_support::add_plane(prm, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    dem::DemParameters::CylinderSpec c;
    c.wall.radius = 0.012;
    c.wall.z_min = 0.0;
    c.wall.z_max = 0.1;
    c.material = prm.materials[0].name;
    prm.cylinders.push_back(c);
    dem::DemSolver s(prm);
    s.run_steps(60000);
    return s;
  }

  /** @brief Bitwise equality of the state, plane force and tally. */
  bool same_state(const dem::DemSolver &a, const dem::DemSolver &b)
  {
    const auto &p = a.particles(), &q = b.particles();
    if (p.size() != q.size())
      return false;
    for (unsigned int i = 0; i < p.size(); ++i)
      if (p.id[i] != q.id[i] || p.x[i] != q.x[i] || p.y[i] != q.y[i] ||
          p.z[i] != q.z[i] || p.vx[i] != q.vx[i] || p.vy[i] != q.vy[i] ||
          p.vz[i] != q.vz[i] || p.wx[i] != q.wx[i] || p.wy[i] != q.wy[i] ||
          p.wz[i] != q.wz[i])
        return false;
    return a.plane_force(0) == b.plane_force(0) &&
           a.last_tally().elastic_energy == b.last_tally().elastic_energy &&
           a.last_tally().n_contacts == b.last_tally().n_contacts;
  }
} // namespace

TEST(ForcePartitions, RunIsBitwiseTheSameForAnyThreadCount)
{
  const dem::DemSolver one = settle(1, 3);
  // the bed is in contact (154 contacts measured): pairs, floor and wall
  // carry load
  ASSERT_GT(one.last_tally().n_contacts, 100u);
  ASSERT_LT(one.plane_force(0)[2], 0.0); // the bed pushes the floor down
  for (const unsigned int threads : {2u, 3u})
    EXPECT_TRUE(same_state(one, settle(threads, 3)))
      << threads << " threads against 1";
}

// The comparison above can fail: another number of partitions sums in
// another order, and the same run then differs by round-off at least.
TEST(ForcePartitions, AnotherPartitionCountSumsInAnotherOrder)
{
  const dem::DemSolver three = settle(2, 3);
  const dem::DemSolver one = settle(2, 1);
  EXPECT_FALSE(same_state(one, three));
  // round-off apart, not another physics: the same bed height within 1 %
  double z_one = 0.0, z_three = 0.0;
  for (unsigned int i = 0; i < one.particles().size(); ++i)
    {
      z_one += one.particles().z[i];
      z_three += three.particles().z[i];
    }
  EXPECT_NEAR(z_one / z_three, 1.0, 0.01);
}
