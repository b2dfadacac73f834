// torshear dem CASE.prm: a DEM scenario from a .prm file.
#include "apps/commands.h"
#include "dem/dem_output.h"
#include "dem/dem_parameters.h"
#include "dem/dem_snapshot.h"
#include "dem/dem_solver.h"
#include "dem/errors.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

namespace torshear::apps
{
  int dem_command(const std::vector<std::string> &args)
  {
    const std::string usage =
      "usage: torshear dem CASE.prm [--restart CHECKPOINT.h5]";
    if (args.size() != 1 && !(args.size() == 3 && args[1] == "--restart"))
      throw InputError(usage);
    dealii::ParameterHandler prm;
    const dem::DemParameters parameters = load_dem_parameters(args[0], prm);

    dem::DemSolver solver(parameters); // validates everything, writes nothing
    const bool restart = args.size() == 3;
    if (restart)
      solver.load_checkpoint(args[2]);
    std::cout << solver.header();
    if (restart)
      std::cout << "restarted from " << args[2] << " at t = " << solver.time()
                << " s (step " << solver.n_steps() << ")\n";

    dem::DemOutput output(solver, parameters.output_directory, restart);
    {
      std::ofstream used(output.directory() + "/parameters_used.prm");
      prm.print_parameters(used, dealii::ParameterHandler::PRM);
    }
    if (!restart)
      output.write_row(solver);
    const double end = parameters.end_time;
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
    dem::DemSnapshot snapshots(output.directory());
    if (parameters.snapshot_interval > 0.0 && !restart)
      snapshots.write(solver);
    const auto loop_start = std::chrono::steady_clock::now();
    while (solver.time() < end * (1.0 - 1.0e-12))
      {
        solver.step();
        if (solver.time() >= next_output * (1.0 - 1.0e-12))
          {
            output.write_row(solver);
            next_output += parameters.output_interval;
          }
        if (solver.time() >= next_snapshot * (1.0 - 1.0e-12))
          {
            snapshots.write(solver);
            next_snapshot += parameters.snapshot_interval;
          }
        if (solver.time() >= next_checkpoint * (1.0 - 1.0e-12))
          {
            output.flush(); // rows up to the checkpoint survive a kill
            solver.save_checkpoint(output.directory() + "/checkpoint.h5");
            next_checkpoint += parameters.checkpoint_interval;
          }
        output.progress(solver, "dem", end, parameters.progress_interval,
                        std::cout);
      }
    const double loop_seconds = std::chrono::duration<double>(
                                  std::chrono::steady_clock::now() - loop_start)
                                  .count();
    std::cout << "stepping loop: " << solver.n_steps() << " steps, "
              << loop_seconds << " s, "
              << solver.n_steps() * double(solver.particles().n_local) /
                   loop_seconds
              << " particle-steps/s, " << solver.neighbors().n_builds
              << " neighbour list builds" << std::endl;
    output.write_final(solver);
    std::cout << "output written to " << output.directory()
              << "/ (energies.csv, final_state.csv, parameters_used.prm)"
              << std::endl;
    return 0;
  }
} // namespace torshear::apps
