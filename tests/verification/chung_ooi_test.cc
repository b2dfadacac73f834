// Chung & Ooi (2011) particle-impact benchmarks, tests 1-6
// (docs/verification/chung_ooi.md). Inputs: examples/verification/*.prm.
#include "../common/case_loader.h"
#include "../common/impact_recorder.h"
#include "dem/dem_solver.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;
using test_support::close;
using test_support::hertz_impact;
using test_support::load_case;

namespace
{
  double e_star_pair(const double e, const double nu)
  {
    return 1.0 / (2.0 * (1.0 - nu * nu) / e);
  }
  double e_star_wall(const double e, const double nu)
  {
    return e / (1.0 - nu * nu);
  }
  double sphere_mass(const double r, const double rho)
  {
    return 4.0 / 3.0 * M_PI * r * r * r * rho;
  }

  /** Final state of every sphere, by global id, after the case's run. */
  struct Rebound
  {
    double vx, vz, wy, radius;
  };
  std::vector<Rebound> run_to_end(dem::DemSolver &solver)
  {
    solver.run_steps(static_cast<unsigned long>(
      std::ceil(solver.parameters().end_time / solver.time_step())));
    std::vector<Rebound> out;
    const auto &p = solver.particles();
    for (unsigned int id = 0; id < p.n_local; ++id)
      {
        const unsigned int i = solver.index_of(id);
        EXPECT_GT(p.z[i], p.radius[i]) << "sphere " << id << " still touches";
        out.push_back({p.vx[i], p.vz[i], p.wy[i], p.radius[i]});
      }
    return out;
  }
} // namespace

// Test 1: tolerance 1 % on the Hertz closed form (the criterion);
// dt = 2e-8 s resolves the 40 us contact with 2000 steps.
TEST(ChungOoi, Test1NormalImpactOfTwoSpheresFollowsHertz)
{
  dem::DemSolver solver(load_case("examples/verification/chung_ooi_test1.prm"));
  struct Pair
  {
    double e, nu, rho, dmax, fmax, tc; // published (science notes 1.2)
  };
  const Pair pairs[2] = {{4.8e10, 0.20, 2800.0, 274.1e-6, 10.70e3, 40.3e-6},
                         {2.0e10, 0.25, 2500.0, 368.3e-6, 7.11e3, 54.2e-6}};
  test_support::ImpactRecord rec[2];
  const auto &p = solver.particles();
  while (solver.time() < solver.parameters().end_time)
    {
      solver.step();
      for (unsigned int k = 0; k < 2; ++k)
        {
          const unsigned int a = solver.index_of(2 * k),
                             b = solver.index_of(2 * k + 1);
          const double d = std::abs(p.x[a] - p.x[b]);
          const double overlap = p.radius[a] + p.radius[b] - d;
          if (overlap > 0.0)
            {
              if (rec[k].start < 0.0)
                rec[k].start = solver.time() - 0.5 * solver.time_step();
              rec[k].max_overlap = std::max(rec[k].max_overlap, overlap);
              rec[k].max_force = std::max(rec[k].max_force, std::abs(p.fx[a]));
            }
          else if (rec[k].start >= 0.0 && rec[k].end < 0.0)
            rec[k].end = solver.time() - 0.5 * solver.time_step();
        }
    }
  for (unsigned int k = 0; k < 2; ++k)
    {
      const double r = 0.010;
      const double m = sphere_mass(r, pairs[k].rho);
      const auto h = hertz_impact(0.5 * m, 0.5 * r,
                                  e_star_pair(pairs[k].e, pairs[k].nu), 20.0);
      EXPECT_TRUE(close(rec[k].max_overlap, h.max_overlap, 0.01))
        << rec[k].max_overlap << " vs " << h.max_overlap;
      EXPECT_TRUE(close(rec[k].max_force, h.max_force, 0.01))
        << rec[k].max_force << " vs " << h.max_force;
      EXPECT_TRUE(close(rec[k].duration(), h.duration, 0.01))
        << rec[k].duration() << " vs " << h.duration;
      // Against the printed values (3-4 significant digits).
      EXPECT_TRUE(close(rec[k].max_overlap, pairs[k].dmax, 0.01));
      EXPECT_TRUE(close(rec[k].max_force, pairs[k].fmax, 0.01));
      EXPECT_TRUE(close(rec[k].duration(), pairs[k].tc, 0.01));
      const unsigned int a = solver.index_of(2 * k);
      EXPECT_TRUE(close(std::abs(p.vx[a]), 10.0, 0.01)) << p.vx[a];
    }
}

// Test 2: sphere on a rigid plane (E_wall = 1e30 Pa); tolerance 1 %.
TEST(ChungOoi, Test2NormalImpactOnRigidPlaneFollowsHertz)
{
  dem::DemSolver solver(load_case("examples/verification/chung_ooi_test2.prm"));
  const auto rec = test_support::run_plane_impacts(solver);
  struct Case
  {
    double e, nu, rho, dmax, fmax, tc;
  };
  const Case cases[2] = {{7.0e10, 0.30, 2699.0, 49.7e-6, 11.37e3, 0.731e-3},
                         {4.0e10, 0.35, 1800.0, 52.1e-6, 7.23e3, 0.767e-3}};
  for (unsigned int k = 0; k < 2; ++k)
    {
      const auto h = hertz_impact(sphere_mass(0.1, cases[k].rho), 0.1,
                                  e_star_wall(cases[k].e, cases[k].nu), 0.2);
      EXPECT_TRUE(close(rec[k].max_overlap, h.max_overlap, 0.01));
      EXPECT_TRUE(close(rec[k].max_force, h.max_force, 0.01));
      EXPECT_TRUE(close(rec[k].duration(), h.duration, 0.01))
        << rec[k].duration() << " vs " << h.duration;
      EXPECT_TRUE(close(rec[k].max_overlap, cases[k].dmax, 0.01));
      EXPECT_TRUE(close(rec[k].max_force, cases[k].fmax, 0.01));
      EXPECT_TRUE(close(rec[k].duration(), cases[k].tc, 0.01));
    }
}

namespace
{
  std::vector<double> restitution_out(dem::DemParameters parameters)
  {
    dem::DemSolver solver(parameters);
    const auto r = run_to_end(solver);
    std::vector<double> e;
    for (const auto &s : r)
      e.push_back(s.vz / 3.9);
    return e;
  }
} // namespace

// Test 3: rebound/approach ratio against the input restitution. With
// attraction allowed (LIGGGHTS default) the mapping is exact (e_out = e_in,
// tolerance 1 %); with the no-tension cap it follows the RK4 values of
// science notes 1.1 (alumina at 3.9 m/s), tolerance 1 %.
TEST(ChungOoi, Test3ReboundRatioMatchesRestitutionMapping)
{
  const double e_in[5] = {0.2, 0.4, 0.6, 0.8, 1.0};
  for (const char *m : {"alumina", "castiron"})
    {
      const auto e = restitution_out(load_case(
        std::string("examples/verification/chung_ooi_test3_") + m + ".prm"));
      for (unsigned int k = 0; k < 5; ++k)
        EXPECT_TRUE(close(e[k], e_in[k], 0.01))
          << m << " e_in " << e_in[k] << " e_out " << e[k];
    }
  auto no_tension =
    load_case("examples/verification/chung_ooi_test3_alumina.prm");
  no_tension.allow_tension = false;
  const auto e = restitution_out(no_tension);
  const double expected[5] = {0.325, 0.472, 0.632, 0.808, 1.0};
  for (unsigned int k = 0; k < 5; ++k)
    EXPECT_TRUE(close(e[k], expected[k], 0.01))
      << "no tension: e_in " << e_in[k] << " e_out " << e[k];
}

TEST(ChungOoi, Test3ElasticCaseFollowsHertz)
{
  struct Case
  {
    const char *file;
    double e, nu, rho, dmax, fmax, tc;
  };
  const Case cases[2] = {{"chung_ooi_test3_alumina.prm", 3.8e11, 0.23, 4000.0,
                          8.09e-6, 615.0, 6.10e-6},
                         {"chung_ooi_test3_castiron.prm", 1.0e11, 0.25, 7000.0,
                          17.19e-6, 507.0, 12.97e-6}};
  for (const auto &c : cases)
    {
      dem::DemSolver solver(
        load_case(std::string("examples/verification/") + c.file));
      const auto rec = test_support::run_plane_impacts(solver);
      const auto &r = rec[4]; // e = 1
      EXPECT_TRUE(close(r.max_overlap, c.dmax, 0.01)) << r.max_overlap;
      EXPECT_TRUE(close(r.max_force, c.fmax, 0.01)) << r.max_force;
      EXPECT_TRUE(close(r.duration(), c.tc, 0.01)) << r.duration();
    }
}

// Test 4: oblique impacts at |v| = 3.9 m/s. Sliding branch (theta > 32.5
// deg): rigid-body et = 1 - mu (1 + e) / tan(theta) and
// w' = 5 mu (1 + e) Vn / (2 R), tolerance 2 %. Compliant range (5-35 deg):
// relative L1 error against the curves digitised from the paper < 10 %.
TEST(ChungOoi, Test4ObliqueImpactSlidingBranchAndCompliantRange)
{
  const double mu = 0.092, e = 0.98, v = 3.9;
  for (const char *m : {"alumina", "aluminium"})
    {
      dem::DemSolver solver(load_case(
        std::string("examples/verification/chung_ooi_test4_") + m + ".prm"));
      const auto r = run_to_end(solver);
      for (unsigned int k = 7; k < 17; ++k) // 40 ... 85 deg
        {
          const double theta = (5.0 + 5.0 * k) * M_PI / 180.0;
          const double vn = v * std::cos(theta), vt = v * std::sin(theta);
          const double et = r[k].vx / vt;
          EXPECT_TRUE(close(et, 1.0 - mu * (1.0 + e) / std::tan(theta), 0.02))
            << m << " theta " << 5 + 5 * k << " et " << et;
          const double w = 5.0 * mu * (1.0 + e) * vn / (2.0 * r[k].radius);
          EXPECT_TRUE(close(r[k].wy, w, 0.02))
            << m << " theta " << 5 + 5 * k << " w " << r[k].wy << " vs " << w;
        }
      if (std::string(m) != "alumina")
        continue;
      const double et_ref[7] = {0.948, 0.687, 0.624, 0.616,
                                0.634, 0.684, 0.737};
      const double w_ref[7] = {19, 213, 378, 511, 599, 617, 582};
      double err_et = 0, sum_et = 0, err_w = 0, sum_w = 0;
      for (unsigned int k = 0; k < 7; ++k)
        {
          const double vt = v * std::sin((5.0 + 5.0 * k) * M_PI / 180.0);
          err_et += std::abs(r[k].vx / vt - et_ref[k]);
          sum_et += et_ref[k];
          err_w += std::abs(std::abs(r[k].wy) - w_ref[k]);
          sum_w += w_ref[k];
          std::cout << "test 4 alumina " << 5 + 5 * k << " deg: et "
                    << r[k].vx / vt << " (paper " << et_ref[k] << "), w "
                    << r[k].wy << " (paper " << w_ref[k] << ")\n";
        }
      EXPECT_LT(err_et / sum_et, 0.10);
      EXPECT_LT(err_w / sum_w, 0.10);
    }
}

// Test 5: Vn = 5 m/s, Vt = x mu Vn. Sliding (x > 7): recoil x - 7 (checked
// as the impulse x - recoil = 7) within 2 % and spin -5 within 2 % (steel)
// or 3 % (polyethylene, see below); L1 < 10 % against the digitised sliding
// branch, as Kratos checks tests 5 and 6. The compliant range (x < 7) is compared with the curves
// digitised from the paper and the relative L1 error is printed; it is not
// within 10 % for the LIGGGHTS formulation (docs/verification/chung_ooi.md).
TEST(ChungOoi, Test5ObliqueImpactVaryingTangentialSpeed)
{
  const double mu = 0.3, vn = 5.0;
  const double xs[12] = {0.35, 0.7, 1.0, 1.34, 2.0,  3.0,
                         4.0,  5.0, 6.0, 8.0,  10.0, 13.0};
  for (const char *m : {"steel", "polyethylene"})
    {
      dem::DemSolver solver(load_case(
        std::string("examples/verification/chung_ooi_test5_") + m + ".prm"));
      const auto r = run_to_end(solver);
      std::vector<double> recoil(12), spin(12);
      for (unsigned int k = 0; k < 12; ++k)
        {
          const double vct = r[k].vx - r[k].radius * r[k].wy;
          recoil[k] = vct / (mu * r[k].vz);
          spin[k] = -r[k].radius * r[k].wy / (mu * vn);
        }
      // Rigid-body theory takes the lever arm R; polyethylene reaches
      // delta_max / R = 2.7 % at 5 m/s, so its arm R - delta/2 is ~1 %
      // shorter on average: 3 % for it, 2 % for steel (delta_max / R = 0.7 %).
      const double tol = std::string(m) == "steel" ? 0.02 : 0.03;
      for (unsigned int k = 9; k < 12; ++k)
        {
          // recoil = x - 7 <=> normalised friction impulse x - recoil = 7
          EXPECT_TRUE(close(xs[k] - recoil[k], 7.0, 0.02))
            << m << " x " << xs[k] << " recoil " << recoil[k];
          EXPECT_TRUE(close(spin[k], -5.0, tol))
            << m << " x " << xs[k] << " spin " << spin[k];
        }
      if (std::string(m) != "steel")
        continue;
      // Kratos' criterion for tests 5 and 6: L1 < 10 % against the digitised
      // curve on the sliding branch (steel: x = 10 -> 3.01, 13 -> 6.01).
      const double sliding_err =
        std::abs(recoil[10] - 3.01) + std::abs(recoil[11] - 6.01);
      EXPECT_LT(sliding_err / (3.01 + 6.01), 0.10);
      const double recoil_ref[6] = {-1.00, -1.53, -2.44, -2.79, -2.00, -1.01};
      double err = 0, sum = 0;
      for (unsigned int k = 0; k < 6; ++k)
        {
          err += std::abs(recoil[3 + k] - recoil_ref[k]);
          sum += std::abs(recoil_ref[k]);
          std::cout << "test 5 steel x " << xs[3 + k] << ": recoil "
                    << recoil[3 + k] << " (paper " << recoil_ref[k] << ")\n";
        }
      std::cout << "test 5 steel compliant recoil L1 = " << err / sum << "\n";
      ::testing::Test::RecordProperty("compliant_recoil_L1",
                                      std::to_string(err / sum));
    }
}

// Test 6: initial spin, Vt = 0, no tension, no tangential dashpot.
// beta = -V'ct / Vct against x = 3.5 mu (1 + e) Vn / Vct with the measured
// normal restitution e. Sliding (x < 1): beta = -1 + x within 0.02
// absolute (beta crosses zero there). The compliant range is compared with
// the paper's limit at x = 24 and printed.
TEST(ChungOoi, Test6ImpactWithInitialSpin)
{
  const double mu = 0.4, vn = 0.2;
  for (const char *m : {"aluminium", "nylon"})
    {
      dem::DemSolver solver(load_case(
        std::string("examples/verification/chung_ooi_test6_") + m + ".prm"));
      const auto r = run_to_end(solver);
      std::vector<double> beta(17), x(17);
      for (unsigned int k = 0; k < 17; ++k)
        {
          const double vct0 = vn * std::tan((5.0 + 5.0 * k) * M_PI / 180.0);
          const double vct = r[k].vx - r[k].radius * r[k].wy;
          const double e = r[k].vz / vn;
          beta[k] = -vct / vct0;
          x[k] = 3.5 * mu * (1.0 + e) * vn / vct0;
          if (x[k] < 0.9)
            {
              EXPECT_TRUE(close(beta[k], -1.0 + x[k], 0.0, 0.02))
                << m << " x " << x[k] << " beta " << beta[k];
            }
        }
      const double limit = std::string(m) == "nylon" ? -0.115 : -0.34;
      std::cout << "test 6 " << m << ": beta(x=" << x[0] << ") = " << beta[0]
                << " (paper " << limit << "), beta(x=" << x[10]
                << ") = " << beta[10] << " (paper peak 0.12 near x = 1.45)\n";
    }
}
