#ifndef TORSHEAR_COUPLING_GAP_TWINS_H
#define TORSHEAR_COUPLING_GAP_TWINS_H

#include "coupling/gap/attribution.h"
#include "coupling/gap/parameters.h"

#include <string>
#include <vector>

namespace torshear::gap
{
  /** @brief A synthetic truth: the model with one effect planted. */
  struct TwinCase
  {
    std::string planted = "none"; ///< effect name, "none" for the null twin
    double value = 0.0;           ///< the planted value (not told)
    ModelCurve truth;             ///< the model run with it, noise-free
    /// the same at the other conditions of the fitting data (e.g. the
    /// other confining pressures): one per library after the first
    std::vector<ModelCurve> other_truths;
  };

  /**
   * @brief The value planted in an effect's twin.
   *
   * baseline: b + f (far - b), far the end of [low, high] farther from the
   * baseline b (the high end on a tie), so every effect is planted at the
   * same fraction of how far its range lets it move from the baseline;
   * range_low: low + f (high - low). Either is clamped to [low, high].
   * @param fraction f in [0, 1]
   */
  double planted_value(const EffectSpec &effect, double fraction,
                       PlantedFrom from);

  /** @brief What the diagnosis answered for one twin. */
  struct TwinOutcome
  {
    std::string planted;
    double planted_value = 0.0;
    unsigned int noise_seed = 0;
    Diagnosis diagnosis;
    std::string found; ///< first of the ranking, or "none"
    double found_value = 0.0, low = 0.0, high = 0.0;
    /// the noise-free planted gap is significant (against the drawn noise)
    bool detectable = false;
    double heldout_before = 0.0, heldout_after = 0.0; ///< chi2, clean truth
    double recovered = 0.0; ///< 1 - sqrt(after / before) on held-out points
  };

  /**
   * @brief The truth with noise at the floor (seeded normal draws): one
   * level factor exp(sd_lnG0 z) on the whole curve, a shape factor
   * exp(sd_shape z) on every point but the first, D + sd_D z.
   */
  TargetCurve noisy_truth(const ModelCurve &truth, const GapNoise &noise,
                          const coupling::StrainBands &bands, unsigned int seed,
                          const std::string &label);

  /**
   * @brief One twin: the diagnosis fits on the noisy truth at the amplitudes
   * not held out, with the planted effect one candidate among the others,
   * and the attributed combination is scored on the held-out amplitudes
   * against the noise-free truth.
   * @param noise the floors the fits and their ranking divide by
   * @param drawn the noise drawn on the truth (noisy_truth), and the floor
   * the baseline's gap is tested against: the baseline is a computed run of
   * the truth's own packing, so nothing else parts the two
   * @param heldout one flag per amplitude of the truth
   */
  TwinOutcome run_twin(const ResponseLibrary &library,
                       const std::vector<std::string> &candidates,
                       const TwinCase &twin, const FitNoise &noise,
                       const GapNoise &drawn,
                       const coupling::StrainBands &bands,
                       const std::vector<bool> &heldout, unsigned int seed);

  /**
   * @brief run_twin on several conditions (libraries[0] is the truth's,
   * libraries[c] the other_truths[c - 1]'s): each condition's truth gets
   * its own noise draw (another specimen: its own level), the fits and the
   * baseline's gap sum over the conditions, and the held-out amplitudes
   * are held out at every condition. One library: run_twin above, draw
   * for draw.
   * @param floors one per library, each condition's own floors (its own
   * emulation error); empty: `noise` at every condition
   */
  TwinOutcome run_twin(const std::vector<const ResponseLibrary *> &libraries,
                       const std::vector<std::string> &candidates,
                       const TwinCase &twin, const FitNoise &noise,
                       const GapNoise &drawn,
                       const coupling::StrainBands &bands,
                       const std::vector<bool> &heldout, unsigned int seed,
                       const std::vector<const FitNoise *> &floors = {});

  /**
   * @brief InputError unless `twin` has one truth per condition (n_libraries
   * of them, at least one) and `n_floors` is 0 or n_libraries; `what` names
   * the twin's use in the message.
   */
  void check_conditions(const std::string &what, const TwinCase &twin,
                        std::size_t n_libraries, std::size_t n_floors);

  /** @brief The seed of condition `condition`'s noise draw (0: `seed`). */
  unsigned int condition_seed(unsigned int seed, std::size_t condition);

  /** @brief run_twin with every fit dividing by the floor `noise`. */
  inline TwinOutcome run_twin(const ResponseLibrary &library,
                              const std::vector<std::string> &candidates,
                              const TwinCase &twin, const GapNoise &noise,
                              const GapNoise &drawn,
                              const coupling::StrainBands &bands,
                              const std::vector<bool> &heldout,
                              const unsigned int seed)
  {
    return run_twin(library, candidates, twin, FitNoise{noise, noise, false},
                    drawn, bands, heldout, seed);
  }

  /** @brief run_twin with the noise drawn at the floor it divides by. */
  inline TwinOutcome run_twin(const ResponseLibrary &library,
                              const std::vector<std::string> &candidates,
                              const TwinCase &twin, const GapNoise &noise,
                              const coupling::StrainBands &bands,
                              const std::vector<bool> &heldout,
                              const unsigned int seed)
  {
    return run_twin(library, candidates, twin, noise, noise, bands, heldout,
                    seed);
  }

  /** @brief Rows: planted (candidates, then none); columns: found. */
  struct ConfusionMatrix
  {
    std::vector<std::string> labels; ///< candidates then "none"
    std::vector<std::vector<unsigned int>> counts;
    unsigned int n_twins = 0, n_correct = 0; ///< effect twins only
    /// null twins, and those of them that reported a gap (their count is
    /// the false-alarm rate: about 5 % of the draws at the 95 % threshold)
    unsigned int n_null = 0, n_null_gap = 0;
    bool null_clean = true; ///< every null twin answered "none"
  };

  ConfusionMatrix confusion_matrix(const std::vector<std::string> &candidates,
                                   const std::vector<TwinOutcome> &outcomes);
} // namespace torshear::gap

#endif
