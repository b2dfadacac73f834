#ifndef TORSHEAR_COUPLING_ANALYSIS_LOOP_SMOOTHING_H
#define TORSHEAR_COUPLING_ANALYSIS_LOOP_SMOOTHING_H

#include "coupling/analysis/hysteresis_loops.h"

namespace torshear::coupling
{
  /**
   * @brief The periodic part of one cycle of a record whose drive period
   * is known (docs/theory/hysteresis_analysis.md, "Periodic fit"): gamma
   * and tau from t0 to t0 + period are fitted by least squares with
   * c + d (t - t_mid) + sum_{k=1..n} a_k sin(k w (t - t0)) + b_k cos(...),
   * w = 2 pi / period, and the fit without its drift term d is returned
   * on m evenly spaced times over the cycle (closed: the last equals the
   * first). Noise above the n-th harmonic and a linear drift are removed;
   * a loop of n or fewer harmonics is reproduced exactly.
   * InputError if the cycle holds fewer than 2 n + 3 samples.
   */
  LoopSeries periodic_fit(const LoopSeries &s, double t0, double period,
                          unsigned int harmonics, unsigned int m = 512);
} // namespace torshear::coupling

#endif
