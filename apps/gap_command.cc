// torshear gap CASE.prm: the sim-to-real gap diagnosis
// (coupling/gap/run.h, docs/theory/gap_diagnosis.md): where the DEM-vs-lab
// gap lies, which candidate effect explains it, how far it shrinks on
// held-out tests, and twin experiments proving the answer on planted effects.
#include "apps/commands.h"
#include "apps/script_directory.h"
#include "common/errors.h"
#include "coupling/gap/report.h"
#include "coupling/gap/run.h"
#include "coupling/torsion/torsion_run.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace torshear::apps
{
  namespace
  {
    coupling::TorsionCase load_case(const std::string &dir,
                                    const std::string &file)
    {
      coupling::TorsionCase c;
      c.file = (std::filesystem::path(dir) / file).lexically_normal().string();
      if (!std::filesystem::exists(c.file))
        throw InputError("'gap diagnosis': the case '" + file + "' (" + c.file +
                         ") does not exist.");
      dealii::ParameterHandler prm;
      c.base = load_specimen_case(c.file, prm, c.specimen, c.test);
      std::ostringstream text;
      prm.print_parameters(text, dealii::ParameterHandler::PRM);
      c.parameters_text = text.str();
      return c;
    }

    // The full baseline is the README's main job (same case, same output
    // directory, bitwise the same twist): when the diagnosis made it, give
    // it the main job's own analysis too (G and D, profiles along the
    // height against the continuum reference, report and figures), so the
    // gap report's "along the height" reads the run it diagnoses.
    // It is a by-product: if it fails, the diagnosis goes on and its report
    // says that the profiles are missing.
    void main_job_analysis(const coupling::TorsionCase &full)
    {
      std::cout << "[gap] the full baseline's own report (torshear run "
                << full.file << " --analyse)" << std::endl;
      try
        {
          const std::string report =
            coupling::run_torsion_test(full.base, full.specimen, full.test,
                                       full.parameters_text,
                                       coupling::TorsionRunMode::analyse,
                                       apps::script_directory(), std::cout);
          std::cout << "[gap] the full baseline's report: " << report
                    << std::endl;
        }
      catch (const std::exception &e)
        {
          std::cout << "[gap] the full baseline's own analysis failed (the "
                       "diagnosis goes on without its profiles): "
                    << e.what() << std::endl;
        }
    }

    struct GapArguments
    {
      std::string file;
      std::vector<std::string> one_run; ///< MODEL EFFECT VALUE, or empty
    };

    // one DEM run of the diagnosis into its cache
    int run_one(const GapArguments &a, const gap::GapParameters &p,
                const coupling::TorsionCase &screening,
                const coupling::TorsionCase &full)
    {
      const std::string &model = a.one_run[0], &effect = a.one_run[1];
      double value = 0.0;
      try
        {
          value = std::stod(a.one_run[2]);
        }
      catch (const std::exception &)
        {
          throw InputError("--one-run: value '" + a.one_run[2] +
                           "' is not a number.");
        }
      gap::run_one_gap_run(p, screening, full, model, effect, value, std::cout);
      if (model == "full" && effect == "none")
        main_job_analysis(full);
      return 0;
    }

    int run(const GapArguments &a)
    {
      dealii::ParameterHandler prm;
      gap::GapParameters::declare(prm);
      dem::read_parameter_file(a.file, prm);
      gap::GapParameters p;
      dem::parse_entries(a.file, [&] { p.parse(prm); });
      p.input_directory = directory_of(a.file);
      // every case is read and checked before anything is written
      const auto screening = load_case(p.input_directory, p.screening_case);
      const auto full = load_case(p.input_directory, p.full_case);
      std::map<std::string, coupling::TorsionCase> others;
      for (const auto &[test, file] : p.heldout_cases)
        others[test] = load_case(p.input_directory, file);
      if (!a.one_run.empty())
        return run_one(a, p, screening, full);
      const std::string self =
        std::filesystem::read_symlink("/proc/self/exe").string();
      const gap::GapChildCommand child =
        [self, prm_file = a.file](const std::string &model,
                                  const std::string &effect,
                                  const double value) {
          char v[32];
          std::snprintf(v, sizeof v, "%.17g", value);
          return std::vector<std::string>{self,  "gap",  prm_file, "--one-run",
                                          model, effect, v};
        };
      const auto results =
        gap::run_gap_diagnosis(p, screening, full, others, std::cout, child);
      if (!std::filesystem::exists(results.full_twist_directory +
                                   "/profiles.csv"))
        main_job_analysis(full);
      std::cout << "report: "
                << gap::write_gap_report(results, apps::script_directory())
                << std::endl;
      return 0;
    }
  } // namespace

  Command add_gap_command(CLI::App &front)
  {
    auto a = std::make_shared<GapArguments>();
    CLI::App *c = add_subcommand(
      front, "gap",
      "Sim-to-real gap diagnosis (docs/theory/gap_diagnosis.md): where the "
      "DEM-vs-lab gap lies, which candidate effect explains it, how far it "
      "shrinks on held-out tests, and twin experiments on planted effects.",
      "torshear gap examples/g1_gap.prm");
    add_case_file(*c, a->file,
                  "the diagnosis (the gap diagnosis section "
                  "and the cases it names)");
    // one DEM run of the diagnosis into its cache: what 'parallel runs'
    // starts as children (not for users; hidden from the help)
    c->add_option("--one-run", a->one_run, "MODEL EFFECT VALUE")
      ->expected(3)
      ->group("");
    return {c, [a] { return run(*a); }, Distribution::one_rank, false};
  }
} // namespace torshear::apps
