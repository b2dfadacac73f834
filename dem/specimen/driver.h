#ifndef TORSHEAR_DEM_SPECIMEN_DRIVER_H
#define TORSHEAR_DEM_SPECIMEN_DRIVER_H

#include "dem/dem_parameters.h"
#include "dem/specimen/attach_membrane.h"
#include "dem/specimen/parameters.h"
#include "dem/specimen/state.h"

#include <ostream>
#include <string>
#include <vector>

namespace torshear::dem
{
  /** @brief Where a specimen run starts. */
  struct SpecimenRunOptions
  {
    unsigned int from_phase = 1; ///< 1-3: from the end of phase N-1
    bool resume = false;         ///< skip finished stages, resume the next
    std::string parameters_text; ///< written as parameters_used.prm
    /// false: a stage that ends at its max time without coming to rest is a
    /// failed build (PhysicsError, exit 3; its end state is kept as
    /// <stage>_not_at_rest.h5); true: it is taken as the next stage's start
    bool accept_not_at_rest = false;
    /// the FE membrane from phase 3 on ('specimen/phase 3/membrane' = fe;
    /// InputError then if empty)
    AttachMembrane attach_membrane;
  };

  /** @brief What one stage ended with. */
  struct SpecimenStageResult
  {
    std::string name;
    double time = 0.0; ///< simulated [s]
    unsigned long steps = 0;
    double wall_seconds = 0.0; ///< of this invocation's stepping
    bool at_rest = false;
    SpecimenSummary summary;
  };

  /**
   * @brief Runs the preparation stages (docs/theory/specimen.md,
   * "Preparation") into dem/output/directory: per stage a subdirectory with
   * the time series, final state, strips.csv, stage.csv and HDF5
   * snapshots, a checkpoint <stage>.h5 at its end (the start of the next),
   * checkpoint.h5 while it runs; specimen_report.md over all stages.
   * InputError before anything is written for bad input or a missing
   * checkpoint.
   * @return the stages run by this call
   */
  std::vector<SpecimenStageResult> run_specimen(const DemParameters &base,
                                                const SpecimenParameters &s,
                                                const SpecimenRunOptions &o,
                                                std::ostream &log);

  /** @brief The end checkpoint of the last stage (the built specimen). */
  std::string specimen_checkpoint(const DemParameters &base);
} // namespace torshear::dem

#endif
