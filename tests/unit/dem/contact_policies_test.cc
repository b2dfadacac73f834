// Every contact policy function against closed-form values
// (docs/theory/contact_hertz_mindlin.md).
#include "common/errors.h"
#include "dem/contact_law_registry.h"
#include "dem/contact_models/damping_viscoelastic.h"
#include "dem/contact_models/normal_hertz.h"
#include "dem/contact_models/rolling_epsd.h"
#include "dem/contact_models/tangential_mindlin.h"
#include "dem/contact_models/tangential_mindlin_incremental.h"
#include "dem/material_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

using namespace torshear::dem;

namespace
{
  Kinematics along_z(const double overlap, const double r_star)
  {
    Kinematics k{};
    k.nz = 1.0;
    k.overlap = overlap;
    k.r_star = r_star;
    k.m_star = 1.0e-3;
    k.lever_i = k.lever_j = r_star;
    return k;
  }
} // namespace

TEST(HertzNormal, ElasticForceScalesWithOverlapToThreeHalves)
{
  const HertzNormal::Params p{1.0e9};
  const double f1 = HertzNormal::evaluate(p, 1.0e-6, 1.0e-3).elastic_force;
  const double f2 = HertzNormal::evaluate(p, 4.0e-6, 1.0e-3).elastic_force;
  EXPECT_NEAR(f2 / f1, 8.0, 1e-12);
}

TEST(HertzNormal, ForceStiffnessAndEnergyMatchClosedForm)
{
  const double e_star = 3.4e10, r_star = 1.5e-3, delta = 2.0e-6;
  const auto r = HertzNormal::evaluate({e_star}, delta, r_star);
  const double f =
    4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta, 1.5);
  EXPECT_NEAR(r.elastic_force, f, 1e-12 * f);
  EXPECT_NEAR(r.stiffness, 2.0 * e_star * std::sqrt(r_star * delta),
              1e-12 * r.stiffness);
  // potential 8/15 E* sqrt(R*) delta^(5/2)
  const double w =
    8.0 / 15.0 * e_star * std::sqrt(r_star) * std::pow(delta, 2.5);
  EXPECT_NEAR(r.elastic_energy, w, 1e-12 * w);
}

TEST(ViscoelasticDamping, BetaAndCoefficientFollowLiggghts)
{
  EXPECT_EQ(damping_beta(1.0), 0.0);
  const double e = 0.2, l = std::log(e);
  EXPECT_NEAR(damping_beta(e), l / std::sqrt(l * l + M_PI * M_PI), 1e-15);
  EXPECT_NEAR(damping_beta(0.2), -0.45595, 1e-5); // |beta| 0.456 (notes 1.1)
  const double s = 1.0e6, m = 2.0e-4;
  const double g = ViscoelasticDamping::coefficient({damping_beta(e)}, s, m);
  EXPECT_NEAR(g,
              -2.0 * std::sqrt(5.0 / 6.0) * damping_beta(e) * std::sqrt(s * m),
              1e-15 * g);
  EXPECT_GT(g, 0.0);
}

TEST(MaterialMixing, EffectiveModuliFollowTheConventions)
{
  Material a, b;
  a.young_modulus = 63e9;
  a.poisson_ratio = 0.256;
  b.young_modulus = 200e9;
  b.poisson_ratio = 0.3;
  a.friction = 0.2;
  b.friction = 0.0;
  a.restitution = 0.2;
  b.restitution = 0.9;
  const PairProperties p = mix(a, b);
  const double ye = 1.0 / ((1 - 0.256 * 0.256) / 63e9 + (1 - 0.09) / 200e9);
  const double ge =
    1.0 / (2 * (2 - 0.256) * (1.256) / 63e9 + 2 * (2 - 0.3) * 1.3 / 200e9);
  EXPECT_NEAR(p.e_star, ye, 1e-12 * ye);
  EXPECT_NEAR(p.g_star, ge, 1e-12 * ge);
  EXPECT_EQ(p.friction, 0.0);
  EXPECT_NEAR(p.beta, damping_beta(0.2), 1e-15);
  // Same material: G* = G / (2 (2 - nu)) with G = E / (2 (1 + nu)).
  const PairProperties s = mix(a, a);
  const double g = 63e9 / (2 * 1.256);
  EXPECT_NEAR(s.g_star, g / (2 * (2 - 0.256)), 1e-12 * s.g_star);
}

TEST(MindlinTangential, StiffnessIsEightGStarA)
{
  const MindlinTangential::Params p{1.0e10, 0.5};
  EXPECT_NEAR(MindlinTangential::stiffness(p, 4e-6, 1e-3),
              8.0 * 1.0e10 * std::sqrt(4e-9), 1e-6);
}

TEST(MindlinTangential, SticksBelowAndSlidesAtTheCoulombLimit)
{
  const MindlinTangential::Params p{1.0e10, 0.5};
  Kinematics k = along_z(4e-6, 1e-3);
  k.vtx = 1.0e-3; // tangential velocity [m/s]
  const double kt = MindlinTangential::stiffness(p, k.overlap, k.r_star);
  MindlinTangential::History h{0.0, 0.0, 0.0};
  // one step of 1e-6 s: xi = 1e-9 m, F = -kt xi (+ dashpot)
  const double gamma = 0.1;
  auto r = MindlinTangential::evaluate(p, k, kt, 1.0e3, gamma, h, 1.0e-6);
  EXPECT_NEAR(h.sx, 1.0e-9, 1e-24);
  EXPECT_NEAR(r.fx, -kt * 1.0e-9 - gamma * 1.0e-3, 1e-12);
  EXPECT_NEAR(r.elastic_energy, 0.5 * kt * 1e-18, 1e-20);
  // large displacement: capped at mu |Fn| = 0.5 N, history reset to F / kt
  h = {1.0, 0.0, 0.0};
  r = MindlinTangential::evaluate(p, k, kt, -1.0, gamma, h, 1.0e-6);
  EXPECT_NEAR(r.fx, -0.5, 1e-12);
  EXPECT_NEAR(h.sx, 0.5 / kt, 1e-15);
  EXPECT_GT(r.dissipated_energy, 0.0);
}

TEST(MindlinTangential, HistoryIsProjectedOntoTheTangentPlane)
{
  const MindlinTangential::Params p{1.0e10, 1.0};
  Kinematics k = along_z(4e-6, 1e-3);
  MindlinTangential::History h{1.0e-9, 0.0, 5.0e-10};
  MindlinTangential::evaluate(p, k, 1.0, 1.0e3, 0.0, h, 1.0e-6);
  EXPECT_EQ(h.sz, 0.0);
  EXPECT_NEAR(h.sx, 1.0e-9, 1e-24);
}

TEST(MindlinIncrementalTangential, IncrementUsesCurrentStiffnessAndRotates)
{
  const MindlinIncrementalTangential::Params p{1.0e10, 0.5};
  Kinematics k = along_z(4e-6, 1e-3);
  k.vtx = 1.0e-3;
  MindlinIncrementalTangential::History h{0.0, 0.0, 0.1}; // rotated into x-y
  const double kt = 2.0e6;
  auto r =
    MindlinIncrementalTangential::evaluate(p, k, kt, 1.0e3, 0.0, h, 1e-6);
  // old force 0.1 N along z has no in-plane direction: dropped, then -kt v dt
  EXPECT_NEAR(r.fx, -kt * 1e-9, 1e-15);
  h = {0.3, 0.4, 0.0};
  r = MindlinIncrementalTangential::evaluate(p, k, kt, 0.2, 0.0, h, 0.0);
  EXPECT_NEAR(std::hypot(r.fx, r.fy), 0.1, 1e-12); // capped at mu Fn
}

TEST(EpsdRolling, SpringThenPlasticLimit)
{
  const EpsdRolling::Params p{0.1};
  Kinematics k = along_z(4e-6, 1e-3);
  k.wrx = 2.0; // relative rolling rate [rad/s]
  EpsdRolling::History h{0.0, 0.0, 0.0};
  const double kn = 1.0e6, fn = 10.0;
  const double kr = 2.25 * kn * 0.1 * 0.1 * 1e-6;
  auto r = EpsdRolling::evaluate(p, k, kn, fn, h, 1.0e-6);
  EXPECT_NEAR(r.mx, -kr * 2.0e-6, 1e-18);
  // twisting about the normal is not rolling
  k.wrx = 0.0;
  k.wrz = 5.0;
  h = {0.0, 0.0, 0.0};
  r = EpsdRolling::evaluate(p, k, kn, fn, h, 1.0e-6);
  EXPECT_EQ(r.mz, 0.0);
  // limit mu_r R* Fn
  k.wrz = 0.0;
  k.wrx = 1.0e6;
  h = {0.0, 0.0, 0.0};
  r = EpsdRolling::evaluate(p, k, kn, fn, h, 1.0);
  EXPECT_NEAR(std::abs(r.mx), 0.1 * 1e-3 * 10.0, 1e-15);
}

TEST(ContactLaw, ForceIsCentralPlusTangentialAndTorquesShareTheContactPoint)
{
  using Law = HertzMindlinLaw;
  Material m;
  const auto params = Law::make_params(mix(m, m), true, true);
  Kinematics k = along_z(4e-6, 1e-3);
  k.lever_i = 1.5e-3;
  k.lever_j = 3.0e-3;
  k.vtx = 0.01;
  Law::History h{};
  const PairForce f = Law::evaluate(params, k, h, 1e-6);
  const double fn =
    HertzNormal::evaluate(params.n, k.overlap, k.r_star).elastic_force;
  EXPECT_NEAR(f.fz, fn, 1e-9 * fn);
  EXPECT_LT(f.fx, 0.0);
  // torque_j / torque_i = lever_j / lever_i (same contact point)
  EXPECT_NEAR(f.tjy / f.tiy, 2.0, 1e-12);
}

namespace
{
  // The full chain of a law's policies, without the law's shortcut for a
  // zero Coulomb limit: what every contact computed before it.
  template <class Law>
  PairForce full_chain(const typename Law::Params &p, const Kinematics &k,
                       typename Law::History &h, const double dt)
  {
    using T = typename Law::TangentialPolicy;
    const NormalResult nr = HertzNormal::evaluate(p.n, k.overlap, k.r_star);
    const double gn =
      ViscoelasticDamping::coefficient(p.d, nr.stiffness, k.m_star);
    const double fn =
      std::max(nr.elastic_force - gn * k.normal_velocity, p.normal_force_floor);
    const double kt = T::stiffness(p.t, k.overlap, k.r_star);
    const double gt = p.tangential_damping *
                      ViscoelasticDamping::coefficient(p.d, kt, k.m_star);
    const TangentialResult tr = T::evaluate(p.t, k, kt, fn, gt, h.t, dt);
    PairForce f{};
    f.fx = fn * k.nx + tr.fx;
    f.fy = fn * k.ny + tr.fy;
    f.fz = fn * k.nz + tr.fz;
    const double cx = k.ny * tr.fz - k.nz * tr.fy;
    const double cy = k.nz * tr.fx - k.nx * tr.fz;
    const double cz = k.nx * tr.fy - k.ny * tr.fx;
    f.tix = -k.lever_i * cx;
    f.tiy = -k.lever_i * cy;
    f.tiz = -k.lever_i * cz;
    f.tjx = -k.lever_j * cx;
    f.tjy = -k.lever_j * cy;
    f.tjz = -k.lever_j * cz;
    f.elastic_energy = nr.elastic_energy + tr.elastic_energy;
    f.dissipated_energy =
      gn * k.normal_velocity * k.normal_velocity * dt + tr.dissipated_energy;
    return f;
  }

  // Random contacts with friction 0 (and a stored history from an earlier
  // friction): the law's shortcut must give the full chain's numbers
  // exactly, and the shortcut must be taken only then.
  template <class Law>
  void expect_frictionless_shortcut_is_exact()
  {
    Material m;
    m.friction = 0.0;
    const auto params = Law::make_params(mix(m, m), false, true);
    ASSERT_TRUE(Law::TangentialPolicy::frictionless(params.t));
    Material rough;
    rough.friction = 1e-12; // the smallest limit still runs the policy
    EXPECT_FALSE(Law::TangentialPolicy::frictionless(
      Law::make_params(mix(rough, rough), false, true).t));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 2000; ++trial)
      {
        Kinematics k{};
        const double nx = u(rng), ny = u(rng), nz = u(rng);
        const double norm = std::sqrt(nx * nx + ny * ny + nz * nz);
        k.nx = nx / norm;
        k.ny = ny / norm;
        k.nz = nz / norm;
        k.overlap = 1e-6 * (1.0 + u(rng));
        k.r_star = 1e-3 * (1.2 + u(rng));
        k.m_star = 1e-5 * (1.5 + u(rng));
        k.lever_i = 2e-3 * (1.1 + u(rng));
        k.lever_j = 1e-3 * (1.1 + u(rng));
        k.normal_velocity = 0.01 * u(rng);
        // a tangential velocity; the zero one at every tenth trial
        const double s = trial % 10 == 0 ? 0.0 : 0.01;
        k.vtx = s * u(rng);
        k.vty = s * u(rng);
        k.vtz = s * u(rng);
        typename Law::History h1{}, h2{};
        h1.t = {1e-7 * u(rng), 1e-7 * u(rng), 1e-7 * u(rng)};
        h2 = h1;
        const PairForce a = Law::evaluate(params, k, h1, 3e-7);
        const PairForce b = full_chain<Law>(params, k, h2, 3e-7);
        ASSERT_EQ(a.fx, b.fx) << trial;
        ASSERT_EQ(a.fy, b.fy) << trial;
        ASSERT_EQ(a.fz, b.fz) << trial;
        for (const auto &[x, y] : {std::pair{a.tix, b.tix},
                                   {a.tiy, b.tiy},
                                   {a.tiz, b.tiz},
                                   {a.tjx, b.tjx},
                                   {a.tjy, b.tjy},
                                   {a.tjz, b.tjz}})
          ASSERT_EQ(x, y) << trial;
        ASSERT_EQ(a.elastic_energy, b.elastic_energy) << trial;
        ASSERT_EQ(a.dissipated_energy, b.dissipated_energy) << trial;
        ASSERT_EQ(h1.t.sx, h2.t.sx) << trial; // both zero (the sign aside)
        ASSERT_EQ(h1.t.sy, h2.t.sy) << trial;
        ASSERT_EQ(h1.t.sz, h2.t.sz) << trial;
        ASSERT_EQ(h1.t.sx, 0.0) << trial;
      }
  }
} // namespace

TEST(ContactLaw, AFrictionlessContactSkipsItsTangentialPolicyWithTheSameNumbers)
{
  expect_frictionless_shortcut_is_exact<HertzMindlinLaw>();
  expect_frictionless_shortcut_is_exact<
    ContactLaw<HertzNormal, ViscoelasticDamping, MindlinIncrementalTangential,
               NoRolling>>();
}

TEST(ContactLaw, TheFrictionlessTestIsLeftOutOnlyForAFrictionalTable)
{
  using Law = HertzMindlinLaw;
  Material rough, smooth;
  smooth.friction = 0.0;
  const auto pr = Law::make_params(mix(rough, rough), false, true);
  const auto ps = Law::make_params(mix(smooth, rough), false, true);
  EXPECT_FALSE(Law::any_frictionless({pr, pr}));
  EXPECT_TRUE(Law::any_frictionless({pr, ps})); // the smaller mu: 0
  // a frictional pair: the same numbers with the test and without it
  Kinematics k = along_z(4e-6, 1e-3);
  k.vtx = 0.01;
  Law::History h1{}, h2{};
  const PairForce a = Law::evaluate<true>(pr, k, h1, 1e-6);
  const PairForce b = Law::evaluate<false>(pr, k, h2, 1e-6);
  EXPECT_NE(a.fx, 0.0);
  EXPECT_EQ(a.fx, b.fx);
  EXPECT_EQ(a.fz, b.fz);
  EXPECT_EQ(a.tiy, b.tiy);
  EXPECT_EQ(h1.t.sx, h2.t.sx);
}

TEST(ContactLawRegistry, UnknownCombinationNamesPathAndChoices)
{
  LawChoice c;
  c.tangential = "none";
  c.rolling = "epsd";
  try
    {
      make_law(c);
      FAIL() << "expected InputError";
    }
  catch (const torshear::InputError &e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("dem/contact"), std::string::npos);
      EXPECT_NE(what.find("hertz/viscoelastic/mindlin/none"),
                std::string::npos);
    }
  EXPECT_EQ(law_name(make_law(LawChoice())), "hertz/viscoelastic/mindlin/none");
}
