// The check behind torshear prm-check (apps/case_check.h).
#include "apps/case_check.h"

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
#include <regex>
#include <sstream>
#include <system_error>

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
      dem::parse_entries(file_name, [&] { p.parse(prm); });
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
      dem::parse_entries(file_name, [&] { p.parse(prm); });
      p.input_directory = directory_of(file_name);
      p.validate();
      dem::SpecimenParameters sp;
      dem::parse_entries(file_name, [&] { sp.parse(prm); });
      const dem::SpecimenBuilder builder(p, sp);
      return "specimen: ok";
    }

    std::string check_torsional_test(dealii::ParameterHandler &prm,
                                     const std::string &file_name)
    {
      dem::TorsionTestParameters t;
      dem::parse_entries(file_name, [&] { t.parse(prm); });
      return "torsional test: " + std::to_string(t.amplitudes_percent.size()) +
             " amplitudes";
    }

    std::string check_curves(dealii::ParameterHandler &prm,
                             const std::string &file_name)
    {
      coupling::CurvesParameters p;
      dem::parse_entries(file_name, [&] { p.parse(prm); });
      p.validate();
      return "curves: " + std::to_string(p.tests.size()) + " tests";
    }

    std::string check_continuum(dealii::ParameterHandler &prm,
                                const std::string &file_name)
    {
      fem::FemParameters p;
      dem::parse_entries(file_name, [&] { p.parse(prm); });
      p.validate();
      return "continuum: " + std::to_string(p.amplitudes.size()) +
             " amplitudes";
    }

    std::string check_gap(dealii::ParameterHandler &prm,
                          const std::string &file_name)
    {
      gap::GapParameters p;
      dem::parse_entries(file_name, [&] { p.parse(prm); });
      // the cases it names must exist and pass
      std::vector<std::string> cases{p.screening_case, p.full_case};
      for (const auto &[test, file] : p.heldout_cases)
        cases.push_back(file);
      for (const auto &c : cases)
        {
          const auto file =
            (std::filesystem::path(directory_of(file_name)) / c).string();
          std::error_code unusable; // a name too long is no file either
          if (!std::filesystem::exists(file, unusable))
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

  } // namespace

  std::string check_case_file(const std::string &file)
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
    return summary;
  }

} // namespace torshear::apps
