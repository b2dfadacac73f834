// Robustness of the loop analysis to noise (docs/verification/loop_noise.md):
// Masing loops of a hyperbolic backbone at gamma_a = 1e-6 (1e-4 %),
// G0 = 130 MPa, gamma_r = 0.06 % (TS1-100-01-like), 100 samples per cycle,
// white Gaussian noise of relative SD sigma on strain and stress.
#include "../common/synthetic_loops.h"
#include "coupling/analysis/degradation_models.h"
#include "coupling/analysis/hysteresis_loops.h"
#include "dem/particle_insertion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace torshear;

namespace
{
  double gaussian(std::uint64_t &state)
  {
    const double u1 = std::max(dem::uniform01(state), 1e-300);
    const double u2 = dem::uniform01(state);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

  struct Stats
  {
    double g_bias, g_sd, d_mean, d_sd;
  };

  Stats study(const double sigma, const unsigned int n_runs)
  {
    const double g0 = 130e6, gr = 6e-4, ga = 1e-6;
    auto backbone = [&](double x) { return g0 * x / (1.0 + std::abs(x) / gr); };
    const auto clean = test_support::masing_series(backbone, ga, 6, 100);
    const double g_true = g0 / (1.0 + ga / gr);
    std::uint64_t state = 2024;
    double sg = 0, sgg = 0, sd = 0, sdd = 0;
    for (unsigned int run = 0; run < n_runs; ++run)
      {
        auto s = clean;
        for (std::size_t k = 0; k < s.time.size(); ++k)
          {
            s.gamma[k] += sigma * ga * gaussian(state);
            s.tau[k] += sigma * g_true * ga * gaussian(state);
          }
        const auto m =
          coupling::average_cycles(coupling::analyse_loops(s), 1, 2);
        const double g = m.secant_modulus / g_true - 1.0;
        sg += g;
        sgg += g * g;
        sd += m.damping_ratio;
        sdd += m.damping_ratio * m.damping_ratio;
      }
    const double n = n_runs;
    return {sg / n, std::sqrt(sgg / n - sg * sg / n / n), sd / n,
            std::sqrt(sdd / n - sd * sd / n / n)};
  }
} // namespace

TEST(LoopNoise, BiasAndSpreadOfModulusAndDamping)
{
  const double d_true = coupling::masing_damping_closed_form(1e-6 / 6e-4);
  std::cout
    << "true D = " << 100 * d_true << " %\n"
    << "sigma [% of amplitude] | G bias [%] | G SD [%] | D mean [%] | D SD [%]\n";
  Stats s[3];
  const double sigmas[3] = {0.01, 0.02, 0.05};
  for (int k = 0; k < 3; ++k)
    {
      s[k] = study(sigmas[k], 400);
      std::cout << 100 * sigmas[k] << " | " << 100 * s[k].g_bias << " | "
                << 100 * s[k].g_sd << " | " << 100 * s[k].d_mean << " | "
                << 100 * s[k].d_sd << "\n";
    }
  // The loop area of white noise grows linearly with sigma: doubling sigma
  // (2 % -> 5 % is x 2.5) scales the spread of D by the same factor (+-25 %).
  EXPECT_NEAR(s[2].d_sd / s[1].d_sd, 2.5, 0.6);
  EXPECT_NEAR(s[1].d_sd / s[0].d_sd, 2.0, 0.5);
  // Peak picking inflates both peak-to-peak values alike: |G bias| stays
  // below the noise level itself.
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(std::abs(s[k].g_bias), sigmas[k]);
}
