#include "dem/stepping_loop.h"

#include "dem/dem_output.h"
#include "dem/dem_parameters.h"
#include "dem/dem_snapshot.h"
#include "dem/dem_solver.h"
#include "dem/stop_request.h"

#include "common/errors.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace torshear::dem
{
  namespace
  {
    /**
     * One step; when a watchdog stops it (PhysicsError), the state of that
     * moment is written for ParaView and for inspection (watchdog/
     * checkpoint.h5, watchdog/snapshot_00000.h5 and snapshots.xmf) and the
     * error rethrown naming them.
     */
    void step_or_keep_evidence(DemSolver &solver, const std::string &directory,
                               const std::string &phase)
    {
      try
        {
          solver.step();
        }
      catch (const PhysicsError &e)
        {
          const std::string dir = directory + "/watchdog";
          std::string kept = " The state of that moment: " + dir +
                             "/checkpoint.h5 and " + dir +
                             "/snapshots.xmf (ParaView).";
          try
            {
              std::filesystem::create_directories(dir);
              solver.save_checkpoint(dir + "/checkpoint.h5");
              DemSnapshot(dir).write(solver);
            }
          catch (const std::exception &w)
            {
              kept = std::string(" Writing the state failed: ") + w.what();
            }
          const std::string what = e.what(), prefix = "PhysicsError: ";
          throw PhysicsError(
            "[" + phase + "] " +
            (what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what) +
            kept);
        }
    }
    /** Writes the checkpoint of a run stopped by @p signal and throws
     *  Interrupted naming it. */
    [[noreturn]] void stop_for_signal(DemSolver &solver, DemOutput &output,
                                      const SteppingLoop &loop,
                                      const int signal, std::ostream &log)
    {
      output.flush();
      solver.save_checkpoint(loop.checkpoint_file);
      std::ostringstream m;
      m << "[" << loop.phase << "] stopped by signal " << signal
        << " at t = " << solver.time() << " s (step " << solver.n_steps()
        << "); checkpoint " << loop.checkpoint_file
        << " written: continue with --resume (torshear run, specimen) "
           "or --restart (torshear dem)";
      log << m.str() << std::endl;
      throw Interrupted(m.str(), signal);
    }
  } // namespace

  double run_stepping_loop(DemSolver &solver, const DemParameters &parameters,
                           DemOutput &output, const SteppingLoop &loop,
                           std::ostream &log)
  {
    if (!loop.restart)
      output.write_row(solver);
    // next output and checkpoint times: the first multiple after now
    auto next_after = [&](const double interval) {
      return interval > 0.0 ?
               (std::floor(solver.time() / interval * (1.0 + 1e-12)) + 1.0) *
                 interval :
               1e300;
    };
    double next_output = next_after(parameters.output_interval);
    double next_checkpoint = next_after(parameters.checkpoint_interval);
    double next_snapshot = next_after(parameters.snapshot_interval);
    // a restart continues the numbering and index of the earlier snapshots
    DemSnapshot snapshots = loop.restart ?
                              DemSnapshot(output.directory(), solver.time()) :
                              DemSnapshot(output.directory());
    double last_snapshot = -1.0;
    if (parameters.snapshot_interval > 0.0 && !loop.restart)
      {
        snapshots.write(solver);
        last_snapshot = solver.time();
      }
    const unsigned long first_step = solver.n_steps();
    const auto start = std::chrono::steady_clock::now();
    const double end = loop.end_time;
    while (solver.time() < end * (1.0 - 1.0e-12))
      {
        step_or_keep_evidence(solver, output.directory(), loop.phase);
        const bool stop = loop.stop && loop.stop(solver);
        if (solver.time() >= next_output * (1.0 - 1.0e-12) || stop)
          {
            output.write_row(solver);
            next_output += parameters.output_interval;
          }
        if (solver.time() >= next_snapshot * (1.0 - 1.0e-12))
          {
            snapshots.write(solver);
            last_snapshot = solver.time();
            next_snapshot += parameters.snapshot_interval;
          }
        if (solver.time() >= next_checkpoint * (1.0 - 1.0e-12))
          {
            output.flush(); // rows up to the checkpoint survive a kill
            solver.save_checkpoint(loop.checkpoint_file);
            next_checkpoint += parameters.checkpoint_interval;
          }
        output.progress(solver, loop.phase, end, parameters.progress_interval,
                        log);
        if (stop)
          break;
        if (const int signal = stop_signal(); signal != 0)
          stop_for_signal(solver, output, loop, signal, log);
      }
    if (parameters.snapshot_interval > 0.0 && last_snapshot != solver.time())
      snapshots.write(solver); // the end state is always in the series
    output.flush();
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    const unsigned long steps = solver.n_steps() - first_step;
    log << "[" << loop.phase << "] stepping loop: " << steps << " steps, "
        << seconds << " s, "
        << (seconds > 0 ? steps * double(solver.particles().n_local) / seconds :
                          0.0)
        << " particle-steps/s, " << solver.neighbors().n_builds
        << " neighbour list builds" << std::endl;
    return seconds;
  }
} // namespace torshear::dem
