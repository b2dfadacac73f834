#ifndef TORSHEAR_COUPLING_GAP_RUN_H
#define TORSHEAR_COUPLING_GAP_RUN_H

#include "coupling/gap/emulation_error.h"
#include "coupling/gap/identifiability.h"
#include "coupling/gap/model_runner.h"
#include "coupling/gap/parameters.h"
#include "coupling/gap/twins.h"

#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace torshear::gap
{
  /** @brief The gap on one held-out lab test before and after. */
  struct HeldoutResult
  {
    std::string test;
    std::string model; ///< which model produced the numbers
    bool evaluated = false;
    std::string note;             ///< why not, if not
    Gap before, after, confirmed; ///< confirmed: the full-specimen run
    bool has_confirmed = false;
  };

  /** @brief Everything `torshear gap` found (written by write_gap_report). */
  struct GapResults
  {
    GapParameters parameters;
    coupling::StrainBands bands;
    std::vector<EffectSpec> catalogue; ///< with the ranges used
    ResponseLibrary screening, full;   ///< responses of both models
    std::map<std::string, std::string> full_source; ///< effect -> how
    ModelCurve screening_baseline, full_baseline;
    std::string full_twist_directory;    ///< its profiles.csv: along the height
    std::vector<ModelCurve> seed_curves; ///< screening packings
    GapNoise noise; ///< lab + full model (cycles, packings): real data
    /// the real data's floor with the emulation error added: what an
    /// emulated (DEM-level) fit divides by when fit_by_level
    GapNoise noise_emulated;
    bool fit_by_level =
      false;                  ///< 'fit noise = by level' with an error measured
    GapNoise twin_noise;      ///< lab + screening model: the twins
    GapNoise twin_drawn;      ///< the noise drawn on the twins' truths
    EmulationError emulation; ///< leave-one-out ('twin model noise')
    bool twin_floor_from_emulation = false; ///< else the model scatter
    std::vector<TargetCurve> fit_targets, heldout_targets, noise_targets;
    Diagnosis diagnosis; ///< real data, full model
    std::vector<HeldoutResult> heldout;
    Gap fit_confirmed; ///< fit tests, confirmed run
    bool has_confirmed = false;
    ModelCurve confirmed_curve; ///< full specimen with effects
    EffectSettings confirmed_settings;
    /// the screening model's responses at the twins' other confinements
    /// ('twin confinements', in that order)
    std::vector<ResponseLibrary> twin_conditions;
    /// their leave-one-out emulation errors, and the floors their twins'
    /// fits divide by ('twin confinement floor')
    std::vector<EmulationError> twin_condition_errors;
    std::vector<GapNoise> twin_condition_noise;
    std::vector<TwinCase> twin_cases;
    std::vector<TwinOutcome> twins;
    std::vector<bool> twin_heldout;
    std::vector<Identifiability> identifiability; ///< one per twin case
    ConfusionMatrix confusion;
    /// the quality gate's readings: screening runs, then full runs (their
    /// `run` prefixed with the model)
    std::vector<RunQuality> quality;
    double seconds_screening = 0.0, seconds_full = 0.0, seconds_total = 0.0;
    unsigned int runs_screening = 0, runs_full = 0;
    /// runs made by child processes side by side ('parallel runs') and
    /// the wall-clock time of that stage [s]
    unsigned int runs_side_by_side = 0;
    double seconds_side_by_side = 0.0;
    unsigned int n_soil_screening = 0, n_soil_full = 0;
  };

  /**
   * @brief `torshear gap` (docs/theory/gap_diagnosis.md): the screening and
   * full baselines, the noise floor, the screening model's responses to
   * every candidate, the diagnosis of the fit tests on the full model (its
   * measurement effects exact, DEM effects carried from the screening
   * model), held-out tests before and after, the top effects run on the
   * full specimen, twin experiments on the screening model. Every DEM run
   * is cached in the output directory: a killed diagnosis resumes.
   */
  /**
   * @brief The command line of a child process that makes one DEM run of
   * the diagnosis into its cache and exits (run_one_gap_run): model
   * "screening" or "full", effect name ("none": the baseline, "seed": the
   * packing of insertion seed `value`), value. Empty: no child processes.
   */
  using GapChildCommand = std::function<std::vector<std::string>(
    const std::string &model, const std::string &effect, double value)>;

  GapResults run_gap_diagnosis(
    const GapParameters &gp, const coupling::TorsionCase &screening,
    const coupling::TorsionCase &full,
    const std::map<std::string, coupling::TorsionCase> &heldout_cases,
    std::ostream &log, const GapChildCommand &child = {});

  /**
   * @brief One DEM run of the diagnosis, into the same cache directory
   * run_gap_diagnosis uses (the child side of `parallel runs`), with one
   * thread. InputError for an unknown model or effect.
   */
  void run_one_gap_run(const GapParameters &gp,
                       const coupling::TorsionCase &screening,
                       const coupling::TorsionCase &full,
                       const std::string &model, const std::string &effect,
                       double value, std::ostream &log);
} // namespace torshear::gap

#endif
