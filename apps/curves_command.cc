// torshear curves CASE.prm: lab curves, model fits, noise floor, residuals
// per strain band, as tables and plots (docs/curves.md).
#include "apps/commands.h"
#include "apps/script_directory.h"
#include "coupling/analysis/curves_parameters.h"
#include "coupling/analysis/curves_report.h"
#include "dem/dem_parameters.h"

#include <iostream>
#include <memory>

namespace torshear::apps
{
  namespace
  {
    int run(const std::string &file)
    {
      dealii::ParameterHandler prm;
      coupling::CurvesParameters::declare(prm);
      dem::read_parameter_file(file, prm);
      coupling::CurvesParameters p;
      dem::parse_entries(file, [&] { p.parse(prm); });
      p.input_directory = directory_of(file);
      const auto files =
        coupling::write_curves_report(p, apps::script_directory() +
                                           "/plot_curves.py");
      for (const auto &f : files)
        std::cout << "wrote " << f << '\n';
      return 0;
    }
  } // namespace

  Command add_curves_command(CLI::App &front)
  {
    auto file = std::make_shared<std::string>();
    CLI::App *c = add_subcommand(
      front, "curves",
      "Lab curves of the study's tests, model fits (Hardin-Drnevich, "
      "Darendeli), noise floor and residuals per strain band, as tables and "
      "plots (docs/curves.md).",
      "torshear curves examples/lab_curves.prm");
    add_case_file(*c, *file, "the curves case (the curves section)");
    return {c, [file] { return run(*file); }, Distribution::one_rank, false};
  }
} // namespace torshear::apps
