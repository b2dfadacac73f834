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
#include <memory>

namespace torshear::apps
{
  namespace
  {
    struct DemArguments
    {
      std::string file, checkpoint;
    };

    int run(const DemArguments &a)
    {
      dealii::ParameterHandler prm;
      const dem::DemParameters parameters = load_dem_parameters(a.file, prm);

      dem::DemSolver solver(parameters); // validates everything, writes nothing
      const bool restart = !a.checkpoint.empty();
      if (restart)
        solver.load_checkpoint(a.checkpoint);
      std::cout << solver.header();
      if (restart)
        std::cout << "restarted from " << a.checkpoint
                  << " at t = " << solver.time() << " s (step "
                  << solver.n_steps() << ")\n";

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
  } // namespace

  Command add_dem_command(CLI::App &front)
  {
    auto a = std::make_shared<DemArguments>();
    CLI::App *c = add_subcommand(
      front, "dem",
      "A DEM scenario from a .prm file: particles, walls, motion groups, "
      "stepping to the end time with energies, snapshots and checkpoints.",
      "torshear dem examples/settling_column_g1.prm --restart "
      "output/settling_column_g1/checkpoint.h5");
    add_case_file(*c, a->file, "the scenario (the dem section)");
    c->add_option("--restart", a->checkpoint,
                  "continue from this checkpoint (HDF5) of the same case")
      ->type_name("CHECKPOINT.h5");
    return {c, [a] { return run(*a); }, Distribution::one_rank, true};
  }
} // namespace torshear::apps
