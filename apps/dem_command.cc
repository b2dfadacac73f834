// torshear dem CASE.prm: a DEM scenario from a .prm file.
#include "apps/commands.h"
#include "dem/dem_output.h"
#include "dem/dem_parameters.h"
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
    if (args.size() != 1)
      throw InputError("usage: torshear dem CASE.prm");
    dealii::ParameterHandler prm;
    const dem::DemParameters parameters = load_dem_parameters(args[0], prm);

    dem::DemSolver solver(parameters); // validates everything, writes nothing
    std::cout << solver.header();

    dem::DemOutput output(solver, parameters.output_directory);
    {
      std::ofstream used(output.directory() + "/parameters_used.prm");
      prm.print_parameters(used, dealii::ParameterHandler::PRM);
    }
    output.write_row(solver);
    const double end = parameters.end_time;
    double next_output = parameters.output_interval;
    const auto loop_start = std::chrono::steady_clock::now();
    while (solver.time() < end * (1.0 - 1.0e-12))
      {
        solver.step();
        if (solver.time() >= next_output * (1.0 - 1.0e-12))
          {
            output.write_row(solver);
            next_output += parameters.output_interval;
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
