#ifndef TORSHEAR_COUPLING_GAP_RUN_STAGES_H
#define TORSHEAR_COUPLING_GAP_RUN_STAGES_H

#include "coupling/gap/run.h"
#include "coupling/gap/run_support.h"

#include <map>
#include <ostream>
#include <string>

/**
 * @file The named stages of run_gap_diagnosis, in the order it calls them;
 * each fills its part of one GapResults (docs/theory/gap_diagnosis.md).
 * Inputs are checked by the first three, before anything is written.
 */
namespace torshear::gap::internal
{
  /** @brief Strain bands, the amplitudes' check, the lab targets. */
  void set_up(const GapParameters &gp, const coupling::TorsionCase &screening,
              const coupling::TorsionCase &full, GapResults &results);

  /** @brief The screening, full and twin-confinement models (checked). */
  GapModels make_models(const GapParameters &gp,
                        const coupling::TorsionCase &screening,
                        const coupling::TorsionCase &full, std::ostream &log);

  /** @brief The candidates with the ranges of the input (checked). */
  void build_catalogue(const GapParameters &gp, const GapModelRunner &screening,
                       GapResults &results);

  /** @brief Runs side by side, the baselines, packings and noise floors. */
  void run_baselines(const GapParameters &gp, GapModels &models,
                     const GapChildCommand &child, std::ostream &log,
                     GapResults &results);

  /** @brief Every candidate's responses of the screening and full models. */
  void run_responses(GapModels &models, std::ostream &log, GapResults &results);

  /**
   * @brief The twins' data at their other confinements: every candidate's
   * responses there (compliance keeps this confinement's spring) and each
   * library's emulation error.
   */
  void run_twin_conditions(GapModels &models, std::ostream &log,
                           GapResults &results);

  /**
   * @brief The diagnosis of the fit tests on the full model; by level, an
   * emulated (DEM-level) fit also misses by the screening library's own
   * error. Returns the full model's curve with the attributed effects.
   */
  ModelCurve fit_real_data(const GapParameters &gp, std::ostream &log,
                           GapResults &results);

  /** @brief The top effects run on the full specimen ('confirm on ...'). */
  void confirm_on_full(const GapParameters &gp, GapModelRunner &full,
                       std::ostream &log, GapResults &results);

  /** @brief The held-out tests before and after (other cases if given). */
  void evaluate_heldout(
    const GapParameters &gp,
    const std::map<std::string, coupling::TorsionCase> &heldout_cases,
    const ModelCurve &attributed, std::ostream &log, GapResults &results);

  /**
   * @brief The twins' floor (the lab's spread and what parts a truth run
   * from its emulation, 'twin model noise') and the noise drawn on them.
   */
  void set_twin_floors(const GapParameters &gp, std::ostream &log,
                       GapResults &results);

  /**
   * @brief Twin experiments: planted cases, what the fitting data can tell
   * apart (identifiability) and the noisy draws with their confusion matrix.
   */
  void run_twins(const GapParameters &gp,
                 const coupling::TorsionCase &screening, GapModels &models,
                 std::ostream &log, GapResults &results);

  /** @brief The quality gate's records and the runs' cost. */
  void collect_costs(const GapModels &models, GapResults &results);
} // namespace torshear::gap::internal

#endif
