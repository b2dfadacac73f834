// torshear dem CASE.prm: a DEM scenario from a .prm file.
#include "apps/commands.h"
#include "common/errors.h"
#include "common/version.h"
#include "dem/dem_output.h"
#include "dem/dem_parameters.h"
#include "dem/dem_solver.h"
#include "dem/stepping_loop.h"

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
      used << "# " << provenance(solver.n_threads()) << "\n";
      prm.print_parameters(used, dealii::ParameterHandler::PRM);
    }
    dem::SteppingLoop loop;
    loop.phase = "dem";
    loop.end_time = parameters.end_time;
    loop.checkpoint_file = output.directory() + "/checkpoint.h5";
    loop.restart = restart;
    dem::run_stepping_loop(solver, parameters, output, loop, std::cout);
    output.write_final(solver);
    std::cout << "output written to " << output.directory()
              << "/ (energies.csv, final_state.csv, parameters_used.prm)"
              << std::endl;
    return 0;
  }
} // namespace torshear::apps
