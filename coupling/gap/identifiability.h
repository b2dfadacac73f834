#ifndef TORSHEAR_COUPLING_GAP_IDENTIFIABILITY_H
#define TORSHEAR_COUPLING_GAP_IDENTIFIABILITY_H

#include "coupling/gap/twins.h"

#include <string>
#include <vector>

namespace torshear::gap
{
  /**
   * @brief Survival function of the noncentral chi2 (dof k, noncentrality
   * lambda) at x (Boost.Math's non_central_chi_squared).
   */
  double noncentral_chi2_sf(double dof, double lambda, double x);

  /** @brief A rival effect fitted alone to a twin's noise-free truth. */
  struct RivalFit
  {
    std::string effect;
    double value = 0.0; ///< its best fit
    double chi2 = 0.0;  ///< noise-free, on the fitting amplitudes
    /// noise-free score (EffectFit::score: chi2, or -2 ln L by level) minus
    /// the planted effect's own
    double delta = 0.0;
    /// probability that the planted effect's fit scores below this one
    /// under the drawn noise: Phi(mean / SD) of the score difference, its
    /// two moments summed residual by residual
    /// (docs/theory/gap_diagnosis.md section 8)
    double p_beaten = 0.0;
  };

  /**
   * @brief What the fitting data can tell about one planted case, before
   * any noise is drawn: how far its truth lies from the baseline
   * (detection) and from the best fit of every other candidate
   * (separation), in the chi2 units of the diagnosis.
   */
  struct Identifiability
  {
    std::string planted;
    double value = 0.0;
    unsigned int n = 0; ///< residuals on the fitting amplitudes
    /// the noncentrality of the baseline's chi2 (divided by the drawn noise)
    double chi2_baseline = 0.0;
    double threshold = 0.0; ///< chi2_quantile_95(n): the gap's significance
    double p_detect = 0.0;  ///< P(noisy baseline chi2 > threshold)
    /// RMS over the fitting residuals of the drawn noise's SD over the
    /// floor's (1 when the noise is drawn at the floor)
    double noise_ratio = 1.0;
    double chi2_self =
      0.0; ///< the planted effect's own best fit (emulation error)
    /// the planted effect's fit: chi2 gained on the baseline against its
    /// floor, noise-free, and the probability that under the drawn noise
    /// the gain passes the fit's test (3.84): Phi((G - 3.84) / SD), the SD
    /// summed residual by residual (2 k sqrt(G) when the noise is drawn at
    /// k times the floor everywhere and the fit meets the truth)
    double fit_gain = 0.0, p_fit = 0.0;
    bool exact = false; ///< the planted effect's fit divides by FitNoise::exact
    std::vector<RivalFit> rivals; ///< every other candidate, nearest first
    /** @brief The nearest rival (empty effect name when there is none). */
    RivalFit nearest() const;
  };

  /**
   * @brief The identifiability of a twin case on the amplitudes not held
   * out: noise-free chi2 of the baseline and of each candidate's best fit
   * against the truth, each fitted alone with fit_effect on `library`.
   * The baseline's gap is scored against `drawn` (as run_twin tests it),
   * so P(detect) is the noncentral chi2's survival at the threshold; for
   * the null case (planted "none") the rivals are empty and p_detect is
   * the false-alarm rate, 0.05 by construction. The planted effect and
   * the rivals are fitted against their floors of `noise`, and ranked by
   * its score; their pair probabilities take the drawn noise residual by
   * residual (the linear and the quadratic term of the noise; the refit
   * under noise is left out).
   */
  Identifiability identifiability(const ResponseLibrary &library,
                                  const std::vector<std::string> &candidates,
                                  const TwinCase &twin, const FitNoise &noise,
                                  const GapNoise &drawn,
                                  const coupling::StrainBands &bands,
                                  const std::vector<bool> &heldout);

  /**
   * @brief identifiability on several conditions (libraries and floors as
   * run_twin's): detection, the fits and their pairs sum over every
   * condition's truth.
   */
  Identifiability
  identifiability(const std::vector<const ResponseLibrary *> &libraries,
                  const std::vector<std::string> &candidates,
                  const TwinCase &twin, const FitNoise &noise,
                  const GapNoise &drawn, const coupling::StrainBands &bands,
                  const std::vector<bool> &heldout,
                  const std::vector<const FitNoise *> &floors = {});

  /** @brief identifiability with every fit dividing by the floor `noise`. */
  inline Identifiability identifiability(
    const ResponseLibrary &library, const std::vector<std::string> &candidates,
    const TwinCase &twin, const GapNoise &noise, const GapNoise &drawn,
    const coupling::StrainBands &bands, const std::vector<bool> &heldout)
  {
    return identifiability(library, candidates, twin,
                           FitNoise{noise, noise, false}, drawn, bands,
                           heldout);
  }

  /** @brief identifiability with the noise drawn at the floor. */
  inline Identifiability identifiability(
    const ResponseLibrary &library, const std::vector<std::string> &candidates,
    const TwinCase &twin, const GapNoise &noise,
    const coupling::StrainBands &bands, const std::vector<bool> &heldout)
  {
    return identifiability(library, candidates, twin, noise, noise, bands,
                           heldout);
  }
} // namespace torshear::gap

#endif
