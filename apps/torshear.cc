// torshear: one front door with subcommands, parsed with CLI11. Each
// command answers --help with its usage, arguments and an example.
#include "apps/commands.h"
#include "apps/script_directory.h"
#include "common/errors.h"
#include "common/version.h"
#include "dem/stop_request.h"
#include "fem/fem_errors.h"

#include <deal.II/base/mpi.h>

#include <cstdlib>
#include <iostream>

namespace
{
  using torshear::apps::Command;

  std::vector<Command> add_commands(CLI::App &front)
  {
    namespace a = torshear::apps;
    return {
      a::add_run_command(front),       a::add_specimen_command(front),
      a::add_gap_command(front),       a::add_dem_command(front),
      a::add_curves_command(front),    a::add_continuum_command(front),
      a::add_loops_command(front),     a::add_measure_command(front),
      a::add_prm_check_command(front), a::add_prm_template_command(front)};
  }

  void print_version()
  {
    std::cout << "torshear " << torshear::version() << "\ncommit "
              << torshear::git_commit() << "\nbuild " << torshear::build_flags()
              << "\nscripts " << torshear::apps::script_directory() << "\n";
  }

  // Only the commands that distribute run on several MPI ranks; any other
  // would run the same job once per rank into the same files.
  void check_ranks(const Command &c)
  {
    const unsigned int n_ranks =
      dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    if (n_ranks > 1 && c.distribution == torshear::apps::Distribution::one_rank)
      throw torshear::InputError(
        "'torshear " + c.parser->get_name() +
        "' runs on one MPI rank (its DEM uses the threads of one process; "
        "'continuum' alone distributes), but it was started on " +
        std::to_string(n_ranks) +
        " ranks: run it without mpirun, or with -np 1.");
  }

  // The parsed command, run; the exit status (2 for bad input, 3 for a
  // physics failure, 128 + signal when stopped at a checkpoint).
  int run(const Command &c)
  {
    try
      {
        check_ranks(c);
        // the commands that step a solver here stop at a checkpoint on
        // SIGTERM / SIGINT (the gap diagnosis's children and pool keep the
        // default: a killed child's run is made again)
        if (c.stops_at_checkpoint)
          torshear::dem::install_stop_handlers();
        return c.run();
      }
    catch (const torshear::dem::Interrupted &e)
      {
        std::cerr << "torshear: " << e.what() << std::endl;
        return 128 + e.signal();
      }
    catch (const torshear::InputError &e)
      {
        std::cerr << e.what() << std::endl;
        return 2;
      }
    catch (const torshear::PhysicsError &e)
      {
        std::cerr << e.what() << std::endl;
        return 3;
      }
    catch (const std::exception &e)
      {
        std::cerr << "torshear: " << e.what() << std::endl;
        return 1;
      }
  }
} // namespace

int main(int argc, char **argv)
{
  // every file is written under a temporary name and renamed when complete,
  // and reading opens files read-write (deal.II's HDF5::File): HDF5's file
  // lock would make two processes reading one specimen (runs side by side)
  // refuse each other. Unless the user decided otherwise, it is off.
  setenv("HDF5_USE_FILE_LOCKING", "FALSE", 0);
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  CLI::App front("torshear: the cyclic torsional shear test on granular "
                 "media, in DEM beside a deal.II continuum model, and the "
                 "diagnosis of where simulation and laboratory disagree.",
                 "torshear");
  front.footer("Each command answers 'torshear COMMAND --help' with its "
               "usage, arguments and an example.\nexit status: 0 ok, 2 bad "
               "input, 3 a physics failure.");
  front.require_subcommand(0, 1);
  bool version = false;
  front.add_flag("--version", version,
                 "print the version, git commit, build flags and the "
                 "scripts' directory");
  const std::vector<Command> commands = add_commands(front);
  try
    {
      front.parse(argc, argv);
    }
  catch (const CLI::CallForHelp &e)
    {
      return front.exit(e);
    }
  catch (const CLI::ParseError &e)
    {
      std::cerr << "torshear: " << e.what()
                << "\nrun 'torshear --help' or 'torshear COMMAND --help' "
                   "for the usage."
                << std::endl;
      return 2;
    }
  if (version)
    {
      print_version();
      return 0;
    }
  for (const Command &c : commands)
    if (c.parser->parsed())
      return run(c);
  std::cerr << front.help();
  return 2;
}
