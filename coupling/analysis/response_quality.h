#ifndef TORSHEAR_COUPLING_ANALYSIS_RESPONSE_QUALITY_H
#define TORSHEAR_COUPLING_ANALYSIS_RESPONSE_QUALITY_H

#include <vector>

namespace torshear::coupling
{
  /**
   * @brief How much of a record over whole drive cycles is not a steady
   * periodic response (docs/theory/gap_diagnosis.md, "Quality gate"):
   * y(t) on [t0, t0 + cycles period] is fitted by least squares with
   * c + d (t - t_mid) + sum_{k=1..n} a_k sin(k w (t - t0)) + b_k cos(...),
   * w = 2 pi / period, and the RMS of the residual is returned divided by
   * the fundamental's amplitude sqrt(a_1^2 + b_1^2) [-]. A steady loop of
   * n or fewer harmonics with a linear drift gives 0; white noise of SD s
   * on a sine of amplitude A gives about s / A; a rearrangement of the
   * packing (a step or a burst in the torque) gives order 1 or more.
   * NaN if the window holds fewer than 2 n + 3 samples or the fundamental
   * vanishes.
   */
  double unsteadiness(const std::vector<double> &time,
                      const std::vector<double> &y, double t0, double period,
                      unsigned int cycles, unsigned int harmonics);
} // namespace torshear::coupling

#endif
