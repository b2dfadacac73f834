#ifndef TORSHEAR_COUPLING_GAP_RUN_SUPPORT_H
#define TORSHEAR_COUPLING_GAP_RUN_SUPPORT_H

#include "coupling/analysis/lab_data.h"
#include "coupling/gap/model_runner.h"
#include "coupling/gap/parameters.h"
#include "coupling/gap/run.h"

#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

/**
 * @file The pieces the stages of run_gap_diagnosis share (coupling/gap/run.cc,
 * coupling/gap/run_twins.cc): not an interface of the library.
 */
namespace torshear::gap::internal
{
  /** @brief The models of one diagnosis: screening, full, twin confinements. */
  struct GapModels
  {
    std::unique_ptr<GapModelRunner> screening, full;
    /// the screening case confined at each of the 'twin confinements'
    std::vector<std::unique_ptr<GapModelRunner>> confined;
    /// the same with their child-process names ("screening@50")
    std::vector<std::pair<std::string, const GapModelRunner *>> confined_models;
  };

  /** @brief The lab curves of one choice of the fit, held-out or noise tests. */
  std::vector<TargetCurve>
  lab_targets(const std::vector<coupling::LabRecord> &records,
              const LabTestChoice &choice, const std::string &entry);

  /**
   * @brief The baseline and the grid over the range: DEM-level effects at
   * n + 1 values over the range, n = grid_points (the baseline is an end
   * of most ranges: n new runs); measurement effects at 21 values (exact).
   */
  std::vector<double> effect_values(const EffectSpec &e);

  /** @brief "200kPa": the name of a twin confinement's runs. */
  std::string confinement_tag(double kpa);
  /** @brief "100 kPa": a confinement in a message. */
  std::string kpa_text(double kpa);
  /** @brief The cache directory of a twin confinement's runs. */
  std::string confinement_runs(const GapParameters &gp, double kpa);

  /**
   * @brief The screening case at another confining pressure: its own
   * specimen, built and confined there (its baseline), its runs beside it.
   */
  coupling::TorsionCase confined_at(const coupling::TorsionCase &screening,
                                    const GapParameters &gp, double kpa);

  /**
   * @brief Every DEM run the diagnosis will need before its first fit made
   * at the same time by child processes of one thread each, into the cache
   * (the sequential stages then find them done; a failed child's run is
   * retried there, in-process). Returns how many runs were made side by
   * side.
   */
  unsigned int prefetch_runs(const GapParameters &gp,
                             const std::vector<EffectSpec> &catalogue,
                             const GapModels &models,
                             const GapChildCommand &child, std::ostream &log);
} // namespace torshear::gap::internal

#endif
