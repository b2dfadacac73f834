#ifndef TORSHEAR_DEM_STEPPING_LOOP_H
#define TORSHEAR_DEM_STEPPING_LOOP_H

#include <functional>
#include <ostream>
#include <string>

namespace torshear::dem
{
  class DemSolver;
  class DemOutput;
  struct DemParameters;

  /** @brief What one stepping loop does besides stepping. */
  struct SteppingLoop
  {
    std::string phase;           ///< name on the progress lines
    double end_time = 0.0;       ///< [s]
    std::string checkpoint_file; ///< written every checkpoint interval
    bool restart = false;        ///< the solver was loaded from a checkpoint
    /// called after every step; true ends the loop before end_time
    std::function<bool(const DemSolver &)> stop;
  };

  /**
   * @brief Steps the solver to loop.end_time (or until loop.stop), writing
   * the time series, HDF5 snapshots and checkpoints at the intervals of
   * `parameters` and progress lines with an ETA to `log`; prints the
   * loop's cost there. On a stop request (stop_request.h) it writes the
   * checkpoint at the end of the current step and throws Interrupted.
   * @return wall-clock seconds of the loop
   */
  double run_stepping_loop(DemSolver &solver, const DemParameters &parameters,
                           DemOutput &output, const SteppingLoop &loop,
                           std::ostream &log);
} // namespace torshear::dem

#endif
