// The apparatus and measurement models of the gap catalogue on recorded
// series with a known answer: each changes what its formula says (G, D or
// the strain axis) and nothing else.
#include "common/errors.h"
#include "coupling/gap/effects.h"
#include "coupling/gap/measurement_chain.h"
#include "coupling/torsion/torsion_results.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;

namespace
{
  constexpr double radius = 0.025, shear_modulus = 100e6, period = 0.01;
  constexpr double r_over_R = 0.8;

  // Kelvin-Voigt soil: tau = G gamma + eta dgamma/dt, D = eta omega / (2 G)
  coupling::TwistSeries kelvin_voigt(const double gamma_a, const double eta)
  {
    coupling::TwistSeries s;
    const double w = 2 * M_PI / period;
    const double jp = 0.5 * M_PI * std::pow(radius, 4), r = r_over_R * radius;
    for (int k = 0; k <= 400; ++k)
      {
        const double t = 2 * period * k / 400.0;
        const double g = gamma_a * std::sin(w * t);
        const double tau =
          shear_modulus * g + eta * gamma_a * w * std::cos(w * t);
        s.time.push_back(t);
        s.gamma.push_back(g);
        s.tau.push_back(tau);
        s.top.push_back(tau * jp / r);
        s.base.push_back(-tau * jp / r);
      }
    return s;
  }

  coupling::AmplitudeResult analyse(const coupling::TwistSeries &s,
                                    const double gamma_a)
  {
    dem::TwistSegment seg;
    seg.t_start = 0.0;
    seg.amplitude_percent = 100 * gamma_a;
    seg.period = period;
    return coupling::analyse_twist_series(s, {seg}, 2, 0, "synthetic").front();
  }

  gap::MeasurementChain chain()
  {
    gap::MeasurementChain c;
    c.radius = radius;
    c.recorded_radius_ratio = c.strain_radius_ratio = r_over_R;
    c.reference_modulus = shear_modulus;
    return c;
  }
} // namespace

TEST(MeasurementChain, NeutralChainChangesNothing)
{
  const auto s = kelvin_voigt(1e-5, 0.0);
  const auto a = analyse(s, 1e-5),
             b = analyse(gap::apply_measurement_chain(s, chain()), 1e-5);
  EXPECT_NEAR(a.modulus, shear_modulus, 1e-3 * shear_modulus);
  EXPECT_DOUBLE_EQ(a.modulus, b.modulus);
  EXPECT_DOUBLE_EQ(a.damping_percent, b.damping_percent);
}

TEST(MeasurementChain, ComplianceInSeriesLowersGAsASpringAndAddsNoDamping)
{
  auto c = chain();
  c.compliance_ratio = 0.25;
  const auto r =
    analyse(gap::apply_measurement_chain(kelvin_voigt(1e-5, 0.0), c), 1e-5);
  // 1/G_app = 1/G + c/G_ref
  EXPECT_NEAR(r.modulus, shear_modulus / 1.25, 1e-3 * shear_modulus);
  EXPECT_NEAR(r.damping_percent, 0.0, 1e-3);
  // a softer soil is less affected: G/G0 flattened
  auto soft = kelvin_voigt(1e-5, 0.0);
  for (auto &t : soft.tau)
    t *= 0.5;
  const auto rs = analyse(gap::apply_measurement_chain(soft, c), 1e-5);
  EXPECT_NEAR(rs.modulus, 0.5 * shear_modulus / (1 + 0.25 * 0.5),
              1e-3 * shear_modulus);
}

TEST(MeasurementChain, MembraneAddsFourGmTmOverRAndDilutesDamping)
{
  auto c = chain();
  c.membrane_shear_stiffness = 5e5; // exaggerated to be measurable: 80 MPa
  const double eta = 2 * 0.05 * shear_modulus / (2 * M_PI / period); // D 5 %
  const auto base = analyse(kelvin_voigt(1e-5, eta), 1e-5);
  EXPECT_GT(base.damping_percent, 4.0);
  const auto r =
    analyse(gap::apply_measurement_chain(kelvin_voigt(1e-5, eta), c), 1e-5);
  const double added = 4 * 5e5 / radius;
  // secant G from the peaks of a Kelvin-Voigt loop: sqrt(G^2 + (eta w)^2)
  const double ew = eta * 2 * M_PI / period;
  EXPECT_NEAR(r.modulus - base.modulus,
              std::hypot(shear_modulus + added, ew) -
                std::hypot(shear_modulus, ew),
              2e-3 * added);
  // the loop's area is the soil's, the stored energy grows with G
  EXPECT_NEAR(r.damping_percent / base.damping_percent,
              base.modulus / r.modulus, 0.01);
  EXPECT_NEAR(r.gamma_percent, base.gamma_percent, 1e-12);
}

TEST(MeasurementChain, StrainRadiusMovesTheStrainAxisOnly)
{
  auto c = chain();
  c.strain_radius_ratio = 0.6;
  const double eta = 2 * 0.03 * shear_modulus / (2 * M_PI / period);
  const auto a = analyse(kelvin_voigt(1e-5, eta), 1e-5);
  const auto b =
    analyse(gap::apply_measurement_chain(kelvin_voigt(1e-5, eta), c), 1e-5);
  EXPECT_NEAR(b.gamma_percent, a.gamma_percent * 0.6 / 0.8, 1e-9);
  EXPECT_NEAR(b.modulus, a.modulus, 1e-6 * a.modulus);
  EXPECT_NEAR(b.damping_percent, a.damping_percent, 1e-9);
}

TEST(MeasurementChain, BadValuesNameTheParameterAndRange)
{
  auto c = chain();
  c.compliance_ratio = -1;
  try
    {
      c.validate();
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("compliance ratio"),
                std::string::npos);
      EXPECT_NE(std::string(e.what()).find("[0, 10]"), std::string::npos);
    }
  c = chain();
  c.strain_radius_ratio = 1.5;
  EXPECT_THROW(c.validate(), InputError);
}

TEST(GapEffects, DemEffectsSetTheirParameterOnly)
{
  dem::DemParameters p;
  p.materials.resize(2);
  p.materials[0].restitution = 0.2;
  p.materials[0].young_modulus = 63e9;
  p.materials[1] = p.materials[0];
  dem::TorsionTestParameters t;
  t.period_factor = 15;
  const auto cat = gap::effect_catalogue(p, t, 0);
  EXPECT_EQ(cat.size(), gap::effect_names().size());
  EXPECT_DOUBLE_EQ(gap::find_effect(cat, "contact damping").baseline, 0.2);
  EXPECT_DOUBLE_EQ(gap::find_effect(cat, "loading rate").baseline, 15);
  EXPECT_THROW(gap::find_effect(cat, "humidity"), InputError);

  auto q = p;
  auto u = t;
  gap::apply_dem_effects({{"contact damping", 0.9}}, 0, q, u);
  EXPECT_DOUBLE_EQ(q.materials[0].restitution, 0.9);
  EXPECT_DOUBLE_EQ(q.materials[0].young_modulus, 63e9);
  EXPECT_DOUBLE_EQ(q.materials[1].restitution, 0.2);
  EXPECT_EQ(q.law.rolling, "none");
  q = p;
  gap::apply_dem_effects({{"rolling resistance", 0.05},
                          {"contact stiffness", 0.5},
                          {"loading rate", 30},
                          {"strain radius", 0.7}},
                         0, q, u);
  EXPECT_EQ(q.law.rolling, "epsd");
  EXPECT_DOUBLE_EQ(q.materials[0].rolling_friction, 0.05);
  EXPECT_DOUBLE_EQ(q.materials[0].young_modulus, 31.5e9);
  EXPECT_DOUBLE_EQ(u.period_factor, 30);
  EXPECT_DOUBLE_EQ(q.materials[0].restitution, 0.2);
  // measurement entries do not make a new run
  EXPECT_EQ(gap::dem_key({{"strain radius", 0.7}, {"membrane stiffness", 100}},
                         cat),
            "baseline");
  EXPECT_EQ(gap::dem_key({{"contact damping", 0.2}}, cat), "baseline");
  EXPECT_EQ(gap::dem_key({{"contact damping", 0.45}}, cat),
            "contact_damping=0.45");
  const auto m = gap::measurement_chain_of({{"strain radius", 0.7},
                                            {"contact damping", 0.45}},
                                           0.025, 0.8, 1e8);
  EXPECT_DOUBLE_EQ(m.strain_radius_ratio, 0.7);
  EXPECT_DOUBLE_EQ(m.compliance_ratio, 0.0);
}
