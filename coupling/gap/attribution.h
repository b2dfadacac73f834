#ifndef TORSHEAR_COUPLING_GAP_ATTRIBUTION_H
#define TORSHEAR_COUPLING_GAP_ATTRIBUTION_H

#include "coupling/gap/effects.h"
#include "coupling/gap/metric.h"

#include <string>
#include <vector>

namespace torshear::gap
{
  /** @brief A model's curves over one effect's values (sorted). */
  struct EffectResponse
  {
    EffectSpec spec;
    std::vector<double> values;     ///< includes the baseline value
    std::vector<ModelCurve> curves; ///< one per value, same amplitudes
  };

  /** @brief The baseline and every candidate's responses of one model. */
  struct ResponseLibrary
  {
    std::string model; ///< e.g. "screening (640 beads)"
    ModelCurve baseline;
    std::vector<EffectResponse> effects;
    const EffectResponse &effect(const std::string &name) const;
  };

  /**
   * @brief The model with `settings`: each effect's change of the baseline,
   * interpolated linearly between its computed values, added (G as a
   * factor, D and the strain axis as differences); exact for one effect at
   * a computed value, first order for combinations
   * (docs/theory/gap_diagnosis.md).
   */
  ModelCurve emulate(const ResponseLibrary &library,
                     const EffectSettings &settings);

  /**
   * @brief `base` with the changes of `from` relative to `from_baseline`
   * (same amplitudes): how a screening model's effect is carried to the
   * full specimen.
   */
  ModelCurve transfer(const ModelCurve &base, const ModelCurve &from,
                      const ModelCurve &from_baseline);

  /** @brief The gap of `model` against every target. */
  Gap total_gap(const ModelCurve &model,
                const std::vector<TargetCurve> &targets, const GapNoise &noise,
                const coupling::StrainBands &bands);

  /**
   * @brief What each fit divides by (docs/theory/gap_diagnosis.md section
   * 8). A fit whose every effect is measurement-level predicts with the
   * baseline run itself through the measurement chain, exact on the
   * library; any other fit's prediction is emulated from DEM runs.
   * by_level: the exact fits divide by `exact` and the emulated ones by
   * `emulated`, fits are ranked by -2 ln L (chi2 + sum of ln sigma^2),
   * which compares fits with different floors, and a fit is significant on
   * the same score, its start (the baseline run: exact) against it;
   * otherwise every fit divides
   * by `emulated` and fits are ranked by chi2.
   */
  struct FitNoise
  {
    GapNoise emulated, exact;
    bool by_level = false;
    /** @brief The floor of a fit with these settings. */
    const GapNoise &of(const ResponseLibrary &library,
                       const EffectSettings &settings) const;
    /**
     * @brief by_level and every effect of `settings` measurement-level (no
     * setting: the baseline run itself).
     */
    bool is_exact(const ResponseLibrary &library,
                  const EffectSettings &settings) const;
  };

  /**
   * @brief One condition of the fitting data, for example one confining
   * pressure: the model's responses there and the targets measured there.
   * An effect's value is one for every condition (a contact law, an
   * apparatus), its response is each condition's own.
   */
  struct FitCondition
  {
    const ResponseLibrary *library = nullptr;
    std::vector<TargetCurve> targets;
    /// this condition's floors (its own emulation error); null: those the
    /// fit is given
    const FitNoise *floors = nullptr;
  };

  /**
   * @brief The gap of the settings, emulated on each condition's library,
   * against that condition's targets, summed over the conditions (the
   * residual keys of a later condition follow the earlier ones' targets).
   */
  Gap total_gap(const std::vector<FitCondition> &data,
                const EffectSettings &settings, const GapNoise &noise,
                const coupling::StrainBands &bands);

  /** @brief One effect fitted on top of fixed settings. */
  struct EffectFit
  {
    std::string effect;
    double value = 0.0;           ///< best fit
    double low = 0.0, high = 0.0; ///< chi2 <= min + 3.84 (95 %, 1 dof)
    Gap before, after; ///< the start and the fit, under the fit's floor
    /// by_level: the start under its own floor (FitNoise::of the fixed
    /// settings; the baseline run is exact)
    Gap start;
    /// before - after; by_level the likelihood ratio, -2 ln L of start
    /// minus that of after on the points both cover
    double delta_chi2 = 0.0;
    bool significant = false; ///< delta_chi2 > 3.84
    /// what the ranking sorts by: chi2 after, or with by_level -2 ln L
    /// after on the target points every fit of the ranking covers
    /// (score_on_common_points; the gain delta_chi2 then counts the points
    /// both the fit and its start cover)
    double score = 0.0;
    bool exact = false; ///< divided by FitNoise::exact
    /** @brief 1 - chi2_after / chi2_before of a band (NaN if no gap). */
    double explained(const std::string &band) const;
  };

  /**
   * @brief Scans the effect's range (401 values) on the emulated model
   * with `fixed` held, minimising the total chi2 against the targets.
   */
  EffectFit fit_effect(const ResponseLibrary &library,
                       const EffectSettings &fixed, const std::string &effect,
                       const std::vector<TargetCurve> &targets,
                       const GapNoise &noise,
                       const coupling::StrainBands &bands);

  /** @brief fit_effect dividing by the floor `noise` gives its settings. */
  EffectFit fit_effect(const ResponseLibrary &library,
                       const EffectSettings &fixed, const std::string &effect,
                       const std::vector<TargetCurve> &targets,
                       const FitNoise &noise,
                       const coupling::StrainBands &bands);

  /**
   * @brief fit_effect on several conditions at once: one value of the
   * effect, the chi2 summed over the conditions (each fit's floor and
   * level from the first condition's library; every library has the same
   * candidates).
   */
  EffectFit fit_effect(const std::vector<FitCondition> &data,
                       const EffectSettings &fixed, const std::string &effect,
                       const FitNoise &noise,
                       const coupling::StrainBands &bands);

  /**
   * @brief Sets every fit's score to its -2 ln L on the residuals all of
   * them have: a candidate that moves the strain axis can lose or gain an
   * end point of the target, and fits are compared on the same points.
   */
  void score_on_common_points(std::vector<EffectFit> &fits);

  /** @brief The answer: ranking, greedy combination, attributed settings. */
  struct Diagnosis
  {
    Gap before;
    /// the baseline's gap significant against the detection floor (the
    /// floor of `before` unless diagnose was given another)
    bool gap_significant = false;
    std::vector<EffectFit> ranking; ///< one-at-a-time, best first
    std::vector<EffectFit> greedy;  ///< accepted additions, in order
    EffectSettings attributed;      ///< the greedy combination
    /** @brief First of the ranking if the gap and its fit are significant. */
    std::string found() const;
  };

  /**
   * @brief Where the gap is (before), each candidate fitted alone and ranked
   * by its chi2 after the fit (ties: catalogue order), then greedy addition:
   * the best significant one is kept and the rest fitted again on top,
   * until none lowers chi2 by more than 3.84. No effect is preferred: the
   * order is the runs' chi2 only.
   */
  Diagnosis diagnose(const ResponseLibrary &library,
                     const std::vector<std::string> &candidates,
                     const std::vector<TargetCurve> &targets,
                     const GapNoise &noise, const coupling::StrainBands &bands);

  /**
   * @brief diagnose with the baseline's gap tested for significance against
   * `detection` instead of `noise` (the fits and their ranking still divide
   * by `noise`): for a twin, whose baseline is a computed run of the
   * truth's own packing, only the noise drawn on the truth parts the two,
   * while an emulated response also carries the library's error.
   */
  Diagnosis diagnose(const ResponseLibrary &library,
                     const std::vector<std::string> &candidates,
                     const std::vector<TargetCurve> &targets,
                     const GapNoise &noise, const GapNoise &detection,
                     const coupling::StrainBands &bands);

  /**
   * @brief diagnose with each fit's floor from `noise` (FitNoise): for a
   * twin, a fit by measurement-level effects alone predicts with the
   * truth's own baseline run and misses it by the drawn noise only.
   */
  Diagnosis diagnose(const ResponseLibrary &library,
                     const std::vector<std::string> &candidates,
                     const std::vector<TargetCurve> &targets,
                     const FitNoise &noise, const GapNoise &detection,
                     const coupling::StrainBands &bands);

  /**
   * @brief diagnose on several conditions at once (fit_effect on
   * `data`): the baseline's gap is every condition's baseline against its
   * targets.
   */
  Diagnosis diagnose(const std::vector<FitCondition> &data,
                     const std::vector<std::string> &candidates,
                     const FitNoise &noise, const GapNoise &detection,
                     const coupling::StrainBands &bands);
} // namespace torshear::gap

#endif
