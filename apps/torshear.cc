// torshear: one front door with subcommands.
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
  void usage(std::ostream &out)
  {
    out << "usage: torshear <command> [arguments]   (torshear --version)\n"
           "commands:\n"
           "  dem CASE.prm            run a DEM scenario\n"
           "  prm-template [--markdown]\n"
           "                          print every parameter with default, "
           "unit, range\n"
           "  prm-check CASE.prm      parse and validate; exit 0 or 2\n"
           "  loops SERIES.csv        G and D per cycle of a time,gamma,tau "
           "record\n"
           "  curves CASE.prm         lab curves, model fits, noise floor, "
           "tables and plots\n"
           "  continuum CASE.prm      deal.II torsion reference of the "
           "specimen\n"
           "  measure CASE.prm [N]   stress and void ratio profile of the "
           "case's particles\n"
           "  run CASE.prm [--resume | --analyse | --rebuild] [--threads N]\n"
           "                          the cyclic torsional shear test end "
           "to end\n"
           "  gap CASE.prm            sim-to-real gap diagnosis: where, "
           "which effect, how much, twins\n"
           "  specimen CASE.prm [--from-phase N | --resume]\n"
           "                          build the torsional shear specimen "
           "(phases 1-3)\n";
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
  if (argc < 2)
    {
      usage(std::cerr);
      return 2;
    }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try
    {
      // only the continuum model distributes over MPI ranks (the DEM runs
      // on the threads of one process): any other command on several ranks
      // would run the same job once per rank into the same files
      const unsigned int n_ranks =
        dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
      if (n_ranks > 1 && command != "continuum")
        throw torshear::InputError(
          "'torshear " + command +
          "' runs on one MPI rank (its DEM uses the "
          "threads of one process; 'continuum' alone distributes), but it "
          "was started on " +
          std::to_string(n_ranks) +
          " ranks: run it without mpirun, or with -np 1.");
      // the commands that step a solver in this process stop at a
      // checkpoint on SIGTERM / SIGINT (the gap diagnosis's children and
      // pool keep the default: a killed child's run is made again)
      if (command == "dem" || command == "run" || command == "specimen")
        torshear::dem::install_stop_handlers();
      if (command == "dem")
        return torshear::apps::dem_command(args);
      if (command == "prm-template")
        return torshear::apps::prm_template_command(args);
      if (command == "prm-check")
        return torshear::apps::prm_check_command(args);
      if (command == "loops")
        return torshear::apps::loops_command(args);
      if (command == "curves")
        return torshear::apps::curves_command(args);
      if (command == "continuum")
        return torshear::apps::continuum_command(args);
      if (command == "measure")
        return torshear::apps::measure_command(args);
      if (command == "run")
        return torshear::apps::run_command(args);
      if (command == "gap")
        return torshear::apps::gap_command(args);
      if (command == "specimen")
        return torshear::apps::specimen_command(args);
      if (command == "--version" || command == "version")
        {
          std::cout << "torshear " << torshear::version() << "\ncommit "
                    << torshear::git_commit() << "\nbuild "
                    << torshear::build_flags() << "\nscripts "
                    << torshear::apps::script_directory() << "\n";
          return 0;
        }
      if (command == "-h" || command == "--help" || command == "help")
        {
          usage(std::cout);
          return 0;
        }
      std::cerr << "torshear: unknown command '" << command << "'\n";
      usage(std::cerr);
      return 2;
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
