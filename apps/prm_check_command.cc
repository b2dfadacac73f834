// torshear prm-check CASE.prm: parse and validate, write nothing.
#include "apps/commands.h"
#include "dem/dem_parameters.h"
#include "dem/dem_solver.h"
#include "dem/errors.h"

#include <iostream>

namespace torshear::apps
{
  int prm_check_command(const std::vector<std::string> &args)
  {
    if (args.size() != 1)
      throw InputError("usage: torshear prm-check CASE.prm");
    dealii::ParameterHandler prm;
    const dem::DemParameters parameters = load_dem_parameters(args[0], prm);
    // Building the solver loads the particles and checks the time step.
    const dem::DemSolver solver(parameters);
    std::cout << args[0] << ": ok (" << solver.particles().n_local
              << " particles, time step " << solver.time_step() << " s)\n";
    return 0;
  }
} // namespace torshear::apps
