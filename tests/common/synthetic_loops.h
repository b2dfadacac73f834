#ifndef TORSHEAR_TESTS_COMMON_SYNTHETIC_LOOPS_H
#define TORSHEAR_TESTS_COMMON_SYNTHETIC_LOOPS_H

#include "coupling/analysis/hysteresis_loops.h"

#include <cmath>
#include <functional>

namespace torshear::test_support
{
  /**
   * @brief Strain-driven Masing record: gamma = gamma_a sin(2 pi t), first a
   * virgin quarter on the backbone F, then Masing branches
   * tau = tau_r + 2 F((gamma - gamma_r) / 2) (science notes 3.5).
   */
  inline coupling::LoopSeries
  masing_series(const std::function<double(double)> &backbone,
                const double gamma_a, const unsigned int n_cycles,
                const unsigned int samples_per_cycle)
  {
    coupling::LoopSeries s;
    const unsigned int n = n_cycles * samples_per_cycle + 1;
    double g_rev = 0.0, t_rev = 0.0;
    bool virgin = true;
    for (unsigned int k = 0; k < n; ++k)
      {
        const double t = static_cast<double>(k) / samples_per_cycle;
        const double g = gamma_a * std::sin(2.0 * M_PI * t);
        const double phase = std::fmod(t, 1.0);
        double tau;
        if (virgin && t <= 0.25)
          tau = backbone(g);
        else
          {
            virgin = false;
            const bool loading = phase < 0.25 || phase >= 0.75;
            g_rev = loading ? -gamma_a : gamma_a;
            t_rev = backbone(g_rev);
            tau = t_rev + 2.0 * backbone((g - g_rev) / 2.0);
          }
        s.time.push_back(t);
        s.gamma.push_back(g);
        s.tau.push_back(tau);
      }
    return s;
  }
} // namespace torshear::test_support

#endif
