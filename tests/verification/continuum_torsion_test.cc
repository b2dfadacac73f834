// Axisymmetric torsion reference against closed forms
// (docs/verification/continuum_torsion.md).
#include "common/errors.h"
#include "coupling/analysis/degradation_models.h"
#include "coupling/analysis/hysteresis_loops.h"
#include "fem/elastic_torsion_3d.h"
#include "fem/fem_errors.h"
#include "fem/torsion_solver.h"

#include <deal.II/base/function.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear;

namespace
{
  fem::FemParameters elastic(const unsigned int degree = 2,
                             const unsigned int refinements = 3)
  {
    fem::FemParameters p;
    p.degree = degree;
    p.refinements = refinements;
    p.shear_modulus = 100e6;
    return p;
  }

  double rel(const double a, const double b)
  {
    return std::abs(a - b) / std::abs(b);
  }
} // namespace

// Uniform G: psi = theta z / H is in the FE space, so torque, twist and
// stress are exact up to the solver tolerance (1e-13): criterion 1e-10.
TEST(ContinuumTorsion, SaintVenantUniformModulusIsExact)
{
  const auto p = elastic();
  fem::TorsionSolver s(p, MPI_COMM_WORLD);
  const double theta = 1e-3;
  s.solve_twist(theta);
  const double t_exact = p.shear_modulus * p.polar_moment() * theta / p.height;
  EXPECT_LT(rel(s.torque(), t_exact), 1e-10) << s.torque() << " vs " << t_exact;
  const auto h = s.height_profile(10);
  for (unsigned int k = 0; k <= 10; ++k)
    {
      EXPECT_NEAR(h.twist[k], theta * h.z[k] / p.height, 1e-10 * theta);
      // the gradient at element edges carries the round-off of psi / h
      EXPECT_NEAR(h.gamma[k], 0.8 * p.radius * theta / p.height,
                  1e-9 * 0.8 * p.radius * theta / p.height);
    }
  const auto rp = s.radial_profile(0.5 * p.height, 200);
  for (unsigned int k = 0; k <= 200; ++k)
    EXPECT_NEAR(rp.tau[k], p.shear_modulus * rp.r[k] * theta / p.height,
                1e-10 * p.shear_modulus * p.radius * theta / p.height);
  // T(R) from tau(r) by the trapezoid rule (200 intervals): error 2.5e-5
  EXPECT_LT(rel(rp.cumulative_torque.back(), t_exact), 1e-4);
}

namespace
{
  // psi = cos(pi r / R) sin(pi z / (2 H)): natural conditions at r = 0, R
  struct Exact : dealii::Function<2>
  {
    double a, b;
    Exact(double r, double h)
      : a(M_PI / r)
      , b(M_PI / (2 * h))
    {}
    double value(const dealii::Point<2> &x, unsigned int = 0) const override
    {
      return std::cos(a * x[0]) * std::sin(b * x[1]);
    }
    dealii::Tensor<1, 2> gradient(const dealii::Point<2> &x,
                                  unsigned int = 0) const override
    {
      dealii::Tensor<1, 2> g;
      g[0] = -a * std::sin(a * x[0]) * std::sin(b * x[1]);
      g[1] = b * std::cos(a * x[0]) * std::cos(b * x[1]);
      return g;
    }
  };
  // f = S(z) [a (3 sin(a r) / r + a cos(a r)) + b^2 cos(a r)] (G = 1)
  struct Source : dealii::Function<2>
  {
    double a, b;
    Source(double r, double h)
      : a(M_PI / r)
      , b(M_PI / (2 * h))
    {}
    double value(const dealii::Point<2> &x, unsigned int = 0) const override
    {
      const double r = std::max(x[0], 1e-300);
      const double radial =
        a * (3.0 * (x[0] > 0 ? std::sin(a * r) / r : a) + a * std::cos(a * r));
      return std::sin(b * x[1]) * (radial + b * b * std::cos(a * x[0]));
    }
  };
} // namespace

// Manufactured solution, r^3-weighted norms: rates p + 1 (L2) and p (H1)
// over three refinements, within 0.15.
TEST(ContinuumTorsion, ManufacturedSolutionConvergesAtTheExpectedOrder)
{
  for (const unsigned int degree : {1u, 2u})
    {
      std::vector<double> l2, h1;
      for (unsigned int ref = 2; ref <= 5; ++ref)
        {
          auto p = elastic(degree, ref);
          p.shear_modulus = 1.0;
          fem::TorsionSolver s(p, MPI_COMM_WORLD);
          const Exact exact(p.radius, p.height);
          const Source source(p.radius, p.height);
          s.solve_manufactured(exact, source);
          const auto e = s.errors(exact);
          l2.push_back(e.first);
          h1.push_back(e.second);
        }
      for (std::size_t k = 1; k < l2.size(); ++k)
        {
          const double rl2 = std::log2(l2[k - 1] / l2[k]);
          const double rh1 = std::log2(h1[k - 1] / h1[k]);
          EXPECT_NEAR(rl2, degree + 1.0, 0.15) << "degree " << degree;
          EXPECT_NEAR(rh1, degree, 0.15) << "degree " << degree;
        }
    }
}

// G(z) from confinement and self-weight (n = 0.5, p_c = 10 kPa, 15.5 kN/m3):
// psi' = T / (J G(z)) exactly, so the apparent modulus is the harmonic mean
// of G over the height; FE error at degree 2, 4 refinements below 1e-6.
TEST(ContinuumTorsion, HeightDependentModulusGivesTheHarmonicMean)
{
  auto p = elastic(2, 4);
  p.pressure_exponent = 0.5;
  p.confining_pressure = 10e3;
  p.unit_weight = 15.5e3;
  p.height = 0.14;
  fem::TorsionSolver s(p, MPI_COMM_WORLD);
  const double theta = 1e-3;
  s.solve_twist(theta);
  double integral = 0.0; // int_0^H dz / G(z), Simpson
  const unsigned int n = 20000;
  for (unsigned int k = 0; k <= n; ++k)
    integral += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) /
                s.g0_at(p.height * k / n);
  integral *= p.height / (3.0 * n);
  const double t_exact = p.polar_moment() * theta / integral;
  EXPECT_LT(rel(s.torque(), t_exact), 1e-6);
  EXPECT_GT(s.g0_at(0.0) / s.g0_at(p.height), 1.05); // G really varies
  const auto h = s.height_profile(7);
  for (unsigned int k = 0; k <= 7; ++k)
    EXPECT_LT(rel(h.gamma[k], 0.8 * p.radius * t_exact /
                                (p.polar_moment() * s.g0_at(h.z[k]))),
              1e-4)
      << "z = " << h.z[k];
}

// Hyperbolic G(gamma), fixed base and rigid top: psi linear in z is exact
// and T = 2 pi G0 gamma_r R^3 [x^3/3 - x^2/2 + x - ln(1 + x)] / x^3,
// x = R theta / (H gamma_r) (science notes 4.3): criterion 1e-4.
TEST(ContinuumTorsion, HyperbolicTorqueMatchesClosedForm)
{
  auto p = elastic(2, 3);
  p.law = fem::ShearStressLaw::Kind::hardin_drnevich;
  p.reference_strain = 6e-4;
  fem::TorsionSolver s(p, MPI_COMM_WORLD);
  for (const double x : {0.1, 1.0, 3.0})
    {
      const double theta = x * p.height * p.reference_strain / p.radius;
      for (unsigned int k = 1; k <= 5; ++k)
        s.solve_twist(theta * k / 5.0);
      const double t_exact = 2.0 * M_PI * p.shear_modulus * p.reference_strain *
                             std::pow(p.radius, 3) *
                             (x * x * x / 3 - x * x / 2 + x - std::log1p(x)) /
                             (x * x * x);
      EXPECT_LT(rel(s.torque(), t_exact), 1e-4)
        << "x " << x << ": " << s.torque() << " vs " << t_exact;
    }
}

// Thin tube (R_i = 0.999 R): the torque-twist loop is that of one material
// point, so its damping is the Masing closed form at x = gamma_m / gamma_r
// (science notes 3.5): criterion 1e-3 relative.
TEST(ContinuumTorsion, ThinTubeLoopDampingMatchesMasingClosedForm)
{
  auto p = elastic(1, 0); // psi linear in z: degree 1 is exact along z
  p.law = fem::ShearStressLaw::Kind::hardin_drnevich;
  p.inner_radius = 0.999 * p.radius;
  fem::TorsionSolver s(p, MPI_COMM_WORLD);
  const double rm = 0.5 * (p.radius + p.inner_radius);
  for (const double x : {0.3, 1.0})
    {
      const double theta_a = x * p.reference_strain * p.height / rm;
      coupling::LoopSeries series;
      // 2.05 cycles: one complete cycle between the up-crossings at t = 1, 2
      const unsigned int steps = 200;
      for (unsigned int k = 1; k <= 2.05 * steps; ++k)
        {
          const double t = double(k) / steps;
          s.solve_twist(theta_a * std::sin(2.0 * M_PI * t), k);
          series.time.push_back(t);
          series.gamma.push_back(s.twist());
          series.tau.push_back(s.torque());
        }
      const auto cycles = coupling::analyse_loops(series);
      ASSERT_GE(cycles.size(), 1u);
      const double d = cycles.back().damping_ratio;
      EXPECT_LT(rel(d, coupling::masing_damping_closed_form(x)), 1e-3)
        << "x " << x << ": " << d << " vs "
        << coupling::masing_damping_closed_form(x);
      s.solve_twist(0.0); // unload before the next amplitude
    }
}

// Same problem distributed over all ranks and on this rank alone:
// torque equal to 1e-10 (run by ctest on 1 and 2 ranks).
TEST(ContinuumTorsion, DistributedAndSerialResultsAgree)
{
  auto p = elastic(2, 3);
  p.law = fem::ShearStressLaw::Kind::darendeli;
  p.curvature = 0.9;
  p.pressure_exponent = 0.5;
  p.unit_weight = 15e3;
  fem::TorsionSolver distributed(p, MPI_COMM_WORLD);
  fem::TorsionSolver serial(p, MPI_COMM_SELF);
  const double theta = 2e-3;
  for (unsigned int k = 1; k <= 4; ++k)
    {
      distributed.solve_twist(theta * k / 4);
      serial.solve_twist(theta * k / 4);
    }
  EXPECT_LT(rel(distributed.torque(), serial.torque()), 1e-10);
  // torque control returns the twist that produced this torque
  fem::TorsionSolver controlled(p, MPI_COMM_WORLD);
  controlled.solve_torque(0.5 * serial.torque());
  controlled.solve_torque(serial.torque());
  EXPECT_LT(rel(controlled.twist(), theta), 1e-8);
}

TEST(ContinuumTorsion, BadInputAndNewtonFailureAreReported)
{
  auto p = elastic();
  p.band_height = 0.2;
  EXPECT_THROW(fem::TorsionSolver(p, MPI_COMM_WORLD), InputError);
  p = elastic();
  p.inner_radius = 0.03;
  try
    {
      fem::TorsionSolver s(p, MPI_COMM_WORLD);
      ADD_FAILURE();
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("inner radius"), std::string::npos);
    }
  p = elastic();
  p.law = fem::ShearStressLaw::Kind::hardin_drnevich;
  p.control = fem::TorsionControl::torque;
  p.amplitudes = {1e6};
  EXPECT_THROW(p.validate(), InputError);
  p = elastic(2, 2);
  p.law = fem::ShearStressLaw::Kind::hardin_drnevich;
  p.newton_max_iterations = 1;
  fem::TorsionSolver s(p, MPI_COMM_WORLD);
  try
    {
      s.solve_twist(0.05, 7); // x = 83 in one step
      ADD_FAILURE();
    }
  catch (const fem::ConvergenceError &e)
    {
      EXPECT_NE(std::string(e.what()).find("load step 7"), std::string::npos)
        << e.what();
    }
}

// Full 3D linear elasticity (vector Q2, cylinder mesh, 2 refinements)
// against the axisymmetric torque: criterion 0.5 % (the issue's). The 3D
// discrete cross-section differs slightly from the circle; its J is printed.
TEST(ContinuumTorsion, FullThreeDimensionalModelAgreesWithAxisymmetric)
{
  auto p = elastic(2, 3);
  p.height = 0.1;
  fem::TorsionSolver axisymmetric(p, MPI_COMM_WORLD);
  const double theta = 1e-3;
  axisymmetric.solve_twist(theta);
  const auto r3 = fem::elastic_torsion_3d(p.radius, p.height, p.shear_modulus,
                                          0.25, theta, 2, 2, MPI_COMM_WORLD);
  std::cout << "3D: " << r3.n_dofs << " dofs, T = " << r3.torque
            << " N m; axisymmetric T = " << axisymmetric.torque()
            << " N m; J_3D / J = " << r3.polar_moment / p.polar_moment()
            << "\n";
  EXPECT_LT(rel(r3.torque, axisymmetric.torque()), 5e-3);
}
