// Loop analysis against closed forms (docs/theory/hysteresis_analysis.md).
// Tolerance: 0.5 % relative or 0.02 percentage points (the issue's), with
// 4000 samples per cycle (polygon area error O(h^2)).
#include "../../common/synthetic_loops.h"
#include "common/errors.h"
#include "coupling/analysis/degradation_models.h"
#include "coupling/analysis/hysteresis_loops.h"
#include "coupling/analysis/loop_smoothing.h"

#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace torshear;

namespace
{
  bool close_d(const double d, const double ref)
  {
    return std::abs(d - ref) <= std::max(0.005 * std::abs(ref), 2.0e-4);
  }
} // namespace

TEST(HysteresisLoops, KelvinVoigtDampingIsOmegaEtaOverTwoG)
{
  const double g = 100e6, eta = 2.0e6, f = 1.0, w = 2.0 * M_PI * f, ga = 1e-4;
  coupling::LoopSeries s;
  for (unsigned int k = 0; k <= 4 * 4000; ++k)
    {
      const double t = k / 4000.0;
      s.time.push_back(t);
      s.gamma.push_back(ga * std::sin(w * t));
      s.tau.push_back(g * ga * std::sin(w * t) +
                      eta * ga * w * std::cos(w * t));
    }
  const auto c = coupling::analyse_loops(s);
  ASSERT_EQ(c.size(), 2u); // up-crossings at t = 1, 2, 3
  for (const auto &r : c)
    {
      EXPECT_TRUE(close_d(r.damping_ratio, w * eta / (2.0 * g)))
        << r.damping_ratio;
      EXPECT_NEAR(r.gamma_amplitude, ga, 1e-9);
      // tau_pp / gamma_pp = sqrt(G^2 + (eta w)^2) for this loop
      EXPECT_NEAR(r.secant_modulus, std::hypot(g, eta * w), 1e-4 * g);
    }
}

TEST(HysteresisLoops, MasingHyperbolicMatchesClosedForm)
{
  const double g0 = 150e6, gr = 5e-4;
  auto backbone = [&](double x) { return g0 * x / (1.0 + std::abs(x) / gr); };
  for (const double x : {0.01, 0.1, 1.0, 10.0})
    {
      const auto c = coupling::analyse_loops(
        test_support::masing_series(backbone, x * gr, 4, 4000));
      ASSERT_GE(c.size(), 2u);
      const auto &r = c[1];
      EXPECT_TRUE(
        close_d(r.damping_ratio, coupling::masing_damping_closed_form(x)))
        << "x " << x << ": " << r.damping_ratio << " vs "
        << coupling::masing_damping_closed_form(x);
      EXPECT_NEAR(r.secant_modulus / (g0 / (1.0 + x)), 1.0, 1e-6);
    }
}

TEST(HysteresisLoops, RambergOsgoodMatchesClosedForm)
{
  // gamma = tau/G0 (1 + alpha |tau/tau_y|^(R-1)); Masing loops, stress driven
  const double g0 = 100e6, tau_y = 50e3, alpha = 1.0, rr = 3.0;
  auto strain = [&](double tau) {
    return tau / g0 * (1.0 + alpha * std::pow(std::abs(tau / tau_y), rr - 1.0));
  };
  for (const double ta : {10e3, 50e3, 150e3})
    {
      coupling::LoopSeries s;
      const unsigned int m = 4000;
      for (unsigned int k = 0; k <= 4 * m; ++k)
        {
          const double t = double(k) / m, phase = std::fmod(t, 1.0);
          const double tau = ta * std::sin(2.0 * M_PI * t);
          double g;
          if (t <= 0.25)
            g = strain(tau);
          else
            {
              const bool loading = phase < 0.25 || phase >= 0.75;
              const double tr = loading ? -ta : ta;
              g = strain(tr) + 2.0 * strain((tau - tr) / 2.0);
            }
          s.time.push_back(t);
          s.gamma.push_back(g);
          s.tau.push_back(tau);
        }
      const auto c = coupling::analyse_loops(s);
      const double ratio = ta / strain(ta) / g0; // G/G0
      const double d = 2.0 / M_PI * (rr - 1.0) / (rr + 1.0) * (1.0 - ratio);
      EXPECT_TRUE(close_d(c[1].damping_ratio, d))
        << c[1].damping_ratio << " vs " << d;
    }
}

TEST(HysteresisLoops, OffsetsAndLinearDriftAreRemoved)
{
  const double g0 = 150e6, gr = 5e-4;
  auto backbone = [&](double x) { return g0 * x / (1.0 + std::abs(x) / gr); };
  const auto clean = test_support::masing_series(backbone, gr, 6, 2000);
  auto shifted = clean;
  for (std::size_t k = 0; k < shifted.time.size(); ++k)
    {
      shifted.gamma[k] += 3e-4 + 2e-6 * shifted.time[k];
      shifted.tau[k] += 20e3 - 500.0 * shifted.time[k];
    }
  coupling::LoopOptions linear;
  linear.detrend = coupling::Detrend::linear;
  const auto a = coupling::analyse_loops(clean);
  const auto b = coupling::analyse_loops(shifted, linear);
  ASSERT_EQ(a.size(), b.size());
  // 2e-6 drift over a cycle is 0.4 % of gamma_a; detrended loops agree
  EXPECT_NEAR(b[2].secant_modulus / a[2].secant_modulus, 1.0, 2e-3);
  EXPECT_NEAR(b[2].damping_ratio, a[2].damping_ratio, 2e-3);
  // the first two cycles, as the study reports
  const auto m = coupling::average_cycles(a, 1, 2);
  EXPECT_NEAR(m.secant_modulus,
              0.5 * (a[0].secant_modulus + a[1].secant_modulus), 1e-6);
}

TEST(HysteresisLoops, BadRecordsGetClearErrors)
{
  coupling::LoopSeries s;
  s.source = "series.csv";
  for (int k = 0; k < 100; ++k)
    {
      s.time.push_back(k * 0.01);
      s.gamma.push_back(std::sin(2 * M_PI * k * 0.01 * 0.7)); // < 1 cycle
      s.tau.push_back(s.gamma.back());
    }
  auto message = [](const coupling::LoopSeries &x) {
    try
      {
        coupling::analyse_loops(x);
      }
    catch (const InputError &e)
      {
        return std::string(e.what());
      }
    return std::string();
  };
  EXPECT_NE(message(s).find("fewer than one full cycle"), std::string::npos)
    << message(s);
  auto flat = s;
  std::fill(flat.gamma.begin(), flat.gamma.end(), 1.0);
  EXPECT_NE(message(flat).find("no reversal"), std::string::npos);
  auto bad = s;
  bad.tau[17] = std::nan("");
  EXPECT_NE(message(bad).find("sample 18"), std::string::npos);
}

TEST(HysteresisLoops, CsvReaderNamesFileAndLine)
{
  const std::string file =
    (std::filesystem::temp_directory_path() / "torshear_loops_bad.csv")
      .string();
  {
    std::ofstream f(file);
    f << "time,gamma,tau\n0,0,0\n0.1,abc,0\n";
  }
  try
    {
      coupling::read_loop_csv(file);
      ADD_FAILURE();
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos)
        << e.what();
    }
  std::filesystem::remove(file);
}

// Periodic fit of a noisy Kelvin-Voigt loop: tau = G gamma + eta dgamma/dt
// plus white noise of 30 % of the stress amplitude (fixed seed), 400 samples
// a cycle. The raw peak-to-peak secant is inflated by the noise peaks; the
// 3-harmonic fit recovers G and D = w eta / (2 G). Tolerances: the standard
// error of a harmonic coefficient is sigma sqrt(2 / N) = 2 % of the
// amplitude; the extremes of three noisy harmonics add a few per cent.
TEST(HysteresisLoops, PeriodicFitFiltersNoise)
{
  const double g = 100e6, ga = 1e-5, period = 0.01, w = 2 * M_PI / period;
  const double eta = 2 * 0.05 * g / w; // D = 5 %
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3 * g * ga);
  coupling::LoopSeries s;
  const unsigned int m = 400;
  for (unsigned int k = 0; k <= 2 * m; ++k)
    {
      const double t = period * k / m;
      s.time.push_back(t);
      s.gamma.push_back(ga * std::sin(w * t));
      s.tau.push_back(g * ga * std::sin(w * t) +
                      eta * ga * w * std::cos(w * t) + noise(rng));
    }
  const std::vector<double> starts{0.0, period, 2 * period};
  coupling::LoopOptions raw, fit;
  raw.detrend = fit.detrend = coupling::Detrend::linear;
  fit.harmonics = 3;
  const auto a = coupling::analyse_loops_at(s, starts, raw);
  const auto b = coupling::analyse_loops_at(s, starts, fit);
  const double g_true = std::hypot(g, eta * w);
  for (unsigned int c = 0; c < 2; ++c)
    {
      EXPECT_GT(a[c].secant_modulus / g_true, 1.4) << "raw, cycle " << c;
      EXPECT_NEAR(b[c].secant_modulus / g_true, 1.0, 0.08)
        << "fit, cycle " << c;
      EXPECT_NEAR(b[c].damping_ratio, 0.05, 0.015) << "fit, cycle " << c;
      EXPECT_EQ(b[c].n_samples, m + 1);
    }
}

// On a clean Masing loop (hyperbolic, gamma_a = gamma_r) the fit with the
// default 7 harmonics stays close to the raw analysis: the loop tips are
// cusps, whose Fourier series converges as 1/k^2, so the truncation costs
// about 1 % of the tip stress and little of the area.
TEST(HysteresisLoops, PeriodicFitKeepsMasingLoops)
{
  const double g0 = 150e6, gr = 5e-4;
  auto backbone = [&](double x) { return g0 * x / (1.0 + std::abs(x) / gr); };
  const auto s = test_support::masing_series(backbone, gr, 3, 400);
  const std::vector<double> starts{1.0, 2.0, 3.0};
  coupling::LoopOptions fit;
  fit.detrend = coupling::Detrend::none;
  fit.harmonics = 7;
  const auto b = coupling::analyse_loops_at(s, starts, fit);
  const double d = coupling::masing_damping_closed_form(1.0);
  for (const auto &r : b)
    {
      EXPECT_NEAR(r.secant_modulus / (g0 / 2.0), 1.0, 0.02) << r.cycle;
      EXPECT_NEAR(r.damping_ratio / d, 1.0, 0.03) << r.cycle;
    }
  coupling::LoopSeries few = s;
  few.time.resize(12);
  few.gamma.resize(12);
  few.tau.resize(12);
  EXPECT_THROW(coupling::periodic_fit(few, 0.0, 1.0, 7), InputError);
}
