// torshear prm-check CASE.prm: parse and validate every module the file
// uses (dem, specimen, torsional test, curves, continuum, gap diagnosis with
// the cases it names); write nothing; exit 0, or 2 with the message.
#include "apps/commands.h"
#include "common/errors.h"
#include "coupling/analysis/curves_parameters.h"
#include "coupling/gap/parameters.h"
#include "dem/dem_parameters.h"
#include "dem/dem_solver.h"
#include "dem/specimen/builder.h"
#include "dem/specimen/torsion_test_parameters.h"
#include "fem/fem_parameters.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>

namespace torshear::apps
{
  namespace
  {
    bool uses(const std::string &text, const std::string &section)
    {
      return std::regex_search(text, std::regex("(^|\\n)\\s*subsection\\s+" +
                                                section + "\\s*(\\n|$)"));
    }
    std::string check_dem(dealii::ParameterHandler &prm,
                          const std::string &file_name)
    {
      dem::DemParameters p;
      p.parse(prm);
      p.input_directory = directory_of(file_name);
      // Building the solver loads the particles and checks the time step.
      const dem::DemSolver solver(p);
      std::ostringstream s;
      s << "dem: " << solver.particles().n_local << " particles, time step "
        << solver.time_step() << " s";
      return s.str();
    }

    std::string check_specimen(dealii::ParameterHandler &prm,
                               const std::string &file_name)
    {
      dem::DemParameters p;
      p.parse(prm);
      p.input_directory = directory_of(file_name);
      p.validate();
      dem::SpecimenParameters sp;
      sp.parse(prm);
      const dem::SpecimenBuilder builder(p, sp);
      return "specimen: ok";
    }

    std::string check_torsional_test(dealii::ParameterHandler &prm,
                                     const std::string &)
    {
      dem::TorsionTestParameters t;
      t.parse(prm);
      return "torsional test: " + std::to_string(t.amplitudes_percent.size()) +
             " amplitudes";
    }

    std::string check_curves(dealii::ParameterHandler &prm, const std::string &)
    {
      coupling::CurvesParameters p;
      p.parse(prm);
      p.validate();
      return "curves: " + std::to_string(p.tests.size()) + " tests";
    }

    std::string check_continuum(dealii::ParameterHandler &prm,
                                const std::string &)
    {
      fem::FemParameters p;
      p.parse(prm);
      p.validate();
      return "continuum: " + std::to_string(p.amplitudes.size()) +
             " amplitudes";
    }

    std::string check_gap(dealii::ParameterHandler &prm,
                          const std::string &file_name)
    {
      gap::GapParameters p;
      p.parse(prm);
      // the cases it names must exist and pass
      std::vector<std::string> cases{p.screening_case, p.full_case};
      for (const auto &[test, file] : p.heldout_cases)
        cases.push_back(file);
      for (const auto &c : cases)
        {
          const auto file =
            (std::filesystem::path(directory_of(file_name)) / c).string();
          if (!std::filesystem::exists(file))
            throw InputError("'gap diagnosis': the case '" + c + "' (" + file +
                             ") does not exist.");
          dealii::ParameterHandler case_prm;
          dem::SpecimenParameters sp;
          dem::TorsionTestParameters tp;
          load_specimen_case(file, case_prm, sp, tp);
        }
      return "gap diagnosis: " + std::to_string(p.candidates.size()) +
             " candidates, " + std::to_string(cases.size()) + " cases";
    }

    int run(const std::string &file)
    {
      std::ifstream in(file);
      if (!in)
        throw InputError("cannot open the parameter file '" + file + "'.");
      std::stringstream text;
      text << in.rdbuf();
      dealii::ParameterHandler prm;
      declare_all_parameters(prm);
      dem::read_parameter_file(file, prm);
      std::string summary;
      const auto add = [&summary](const std::string &part) {
        summary += (summary.empty() ? "" : "; ") + part;
      };
      if (uses(text.str(), "dem"))
        add(check_dem(prm, file));
      if (uses(text.str(), "specimen"))
        add(check_specimen(prm, file));
      if (uses(text.str(), "torsional test"))
        add(check_torsional_test(prm, file));
      if (uses(text.str(), "curves"))
        add(check_curves(prm, file));
      if (uses(text.str(), "continuum"))
        add(check_continuum(prm, file));
      if (uses(text.str(), "gap diagnosis"))
        add(check_gap(prm, file));
      if (summary.empty())
        throw InputError(file + " uses no known module (subsection dem, "
                                "curves, continuum or gap diagnosis).");
      std::cout << file << ": ok (" << summary << ")\n";
      return 0;
    }
  } // namespace

  Command add_prm_check_command(CLI::App &front)
  {
    auto file = std::make_shared<std::string>();
    CLI::App *c = add_subcommand(
      front, "prm-check",
      "Parse and validate every module a .prm file uses (dem, specimen, "
      "torsional test, curves, continuum, gap diagnosis with the cases it "
      "names); write nothing; exit 0, or 2 naming the entry.",
      "torshear prm-check examples/g1_ts_test.prm");
    add_case_file(*c, *file, "the file to check");
    return {c, [file] { return run(*file); }, Distribution::one_rank, false};
  }
} // namespace torshear::apps
