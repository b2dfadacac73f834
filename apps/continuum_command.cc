// torshear continuum CASE.prm: the deal.II torsion reference of the
// specimen; loops, G and D the lab way beside the true local values,
// profiles, VTU/PVD and CSV (docs/continuum.md).
#include "apps/commands.h"
#include "apps/script_directory.h"
#include "coupling/torsion/continuum_report.h"
#include "dem/dem_parameters.h"
#include "fem/fem_parameters.h"

#include <deal.II/base/mpi.h>

#include <iostream>
#include <memory>

namespace torshear::apps
{
  namespace
  {
    int run(const std::string &file)
    {
      dealii::ParameterHandler prm;
      declare_all_parameters(prm);
      dem::read_parameter_file(file, prm);
      fem::FemParameters p;
      dem::parse_entries(file, [&] { p.parse(prm); });
      p.validate();
      const bool root =
        dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
      coupling::run_continuum(p, prm, apps::script_directory(),
                              root ? &std::cout : nullptr);
      return 0;
    }
  } // namespace

  Command add_continuum_command(CLI::App &front)
  {
    auto file = std::make_shared<std::string>();
    CLI::App *c = add_subcommand(
      front, "continuum",
      "The deal.II torsion reference of the specimen (distributes over MPI "
      "ranks): loops, G and D the lab way beside the true local values, "
      "profiles, VTU/PVD and CSV (docs/continuum.md).",
      "mpirun -np 2 torshear continuum examples/continuum_g1.prm");
    add_case_file(*c, *file, "the continuum case (the continuum section)");
    return {c, [file] { return run(*file); }, Distribution::all_ranks, false};
  }
} // namespace torshear::apps
