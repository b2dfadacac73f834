// torshear continuum CASE.prm: the deal.II torsion reference of the
// specimen; loops, G and D the lab way beside the true local values,
// profiles, VTU/PVD and CSV (docs/continuum.md).
#include "apps/commands.h"
#include "apps/script_directory.h"
#include "common/errors.h"
#include "coupling/torsion/continuum_report.h"
#include "dem/dem_parameters.h"
#include "fem/fem_parameters.h"

#include <deal.II/base/mpi.h>

#include <iostream>

namespace torshear::apps
{
  int continuum_command(const std::vector<std::string> &args)
  {
    if (args.size() != 1)
      throw InputError("usage: torshear continuum CASE.prm");
    dealii::ParameterHandler prm;
    declare_all_parameters(prm);
    dem::read_parameter_file(args[0], prm);
    fem::FemParameters p;
    p.parse(prm);
    p.validate();
    const bool root =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    coupling::run_continuum(p, prm, apps::script_directory(),
                            root ? &std::cout : nullptr);
    return 0;
  }
} // namespace torshear::apps
