// torshear prm-check CASE.prm: parse and validate every module the file
// uses (dem, specimen, torsional test, curves, continuum, gap diagnosis with
// the cases it names); write nothing; exit 0, or 2 with the message.
#include "apps/commands.h"
#include "coupling/curves_parameters.h"
#include "coupling/gap_parameters.h"
#include "dem/dem_parameters.h"
#include "dem/dem_solver.h"
#include "dem/specimen_builder.h"
#include "dem/torsion_test_parameters.h"
#include "dem/errors.h"
#include "fem/fem_parameters.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

namespace torshear::apps
{
  namespace
  {
    bool uses(const std::string &text, const std::string &section)
    {
      return std::regex_search(
        text, std::regex("(^|\\n)\\s*subsection\\s+" + section + "\\s*(\\n|$)"));
    }
  } // namespace

  int prm_check_command(const std::vector<std::string> &args)
  {
    if (args.size() != 1)
      throw InputError("usage: torshear prm-check CASE.prm");
    std::ifstream in(args[0]);
    if (!in)
      throw InputError("cannot open the parameter file '" + args[0] + "'.");
    std::stringstream text;
    text << in.rdbuf();
    dealii::ParameterHandler prm;
    declare_all_parameters(prm);
    dem::read_parameter_file(args[0], prm);
    std::string summary;
    if (uses(text.str(), "dem"))
      {
        dem::DemParameters p;
        p.parse(prm);
        p.input_directory = directory_of(args[0]);
        // Building the solver loads the particles and checks the time step.
        const dem::DemSolver solver(p);
        std::ostringstream s;
        s << "dem: " << solver.particles().n_local << " particles, time step "
          << solver.time_step() << " s";
        summary += s.str();
      }
    if (uses(text.str(), "specimen"))
      {
        dem::DemParameters p;
        p.parse(prm);
        p.input_directory = directory_of(args[0]);
        p.validate();
        dem::SpecimenParameters sp;
        sp.parse(prm);
        const dem::SpecimenBuilder builder(p, sp);
        summary += std::string(summary.empty() ? "" : "; ") + "specimen: ok";
      }
    if (uses(text.str(), "torsional test"))
      {
        dem::TorsionTestParameters t;
        t.parse(prm);
        summary += std::string(summary.empty() ? "" : "; ") + "torsional test: " +
                   std::to_string(t.amplitudes_percent.size()) + " amplitudes";
      }
    if (uses(text.str(), "curves"))
      {
        coupling::CurvesParameters p;
        p.parse(prm);
        p.validate();
        summary += std::string(summary.empty() ? "" : "; ") + "curves: " +
                   std::to_string(p.tests.size()) + " tests";
      }
    if (uses(text.str(), "continuum"))
      {
        fem::FemParameters p;
        p.parse(prm);
        p.validate();
        summary += std::string(summary.empty() ? "" : "; ") + "continuum: " +
                   std::to_string(p.amplitudes.size()) + " amplitudes";
      }
    if (uses(text.str(), "gap diagnosis"))
      {
        coupling::GapParameters p;
        p.parse(prm);
        // the cases it names must exist and pass
        std::vector<std::string> cases{p.screening_case, p.full_case};
        for (const auto &[test, file] : p.heldout_cases)
          cases.push_back(file);
        for (const auto &c : cases)
          {
            const auto file = (std::filesystem::path(directory_of(args[0])) / c).string();
            if (!std::filesystem::exists(file))
              throw InputError("'gap diagnosis': the case '" + c + "' (" + file +
                               ") does not exist.");
            dealii::ParameterHandler case_prm;
            dem::SpecimenParameters sp;
            dem::TorsionTestParameters tp;
            load_specimen_case(file, case_prm, sp, tp);
          }
        summary += std::string(summary.empty() ? "" : "; ") + "gap diagnosis: " +
                   std::to_string(p.candidates.size()) + " candidates, " +
                   std::to_string(cases.size()) + " cases";
      }
    if (summary.empty())
      throw InputError(args[0] + " uses no known module (subsection dem, "
                                 "curves, continuum or gap diagnosis).");
    std::cout << args[0] << ": ok (" << summary << ")\n";
    return 0;
  }
} // namespace torshear::apps
