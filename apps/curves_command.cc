// torshear curves CASE.prm: lab curves, model fits, noise floor, residuals
// per strain band, as tables and plots (docs/curves.md).
#include "apps/commands.h"
#include "apps/script_directory.h"
#include "common/errors.h"
#include "coupling/analysis/curves_parameters.h"
#include "coupling/analysis/curves_report.h"
#include "dem/dem_parameters.h"

#include <iostream>

namespace torshear::apps
{
  int curves_command(const std::vector<std::string> &args)
  {
    if (args.size() != 1)
      throw InputError("usage: torshear curves CASE.prm");
    dealii::ParameterHandler prm;
    coupling::CurvesParameters::declare(prm);
    dem::read_parameter_file(args[0], prm);
    coupling::CurvesParameters p;
    p.parse(prm);
    p.input_directory = directory_of(args[0]);
    const auto files =
      coupling::write_curves_report(p, apps::script_directory() +
                                         "/plot_curves.py");
    for (const auto &f : files)
      std::cout << "wrote " << f << '\n';
    return 0;
  }
} // namespace torshear::apps
