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
  } // namespace

  int gap_command(const std::vector<std::string> &args)
  {
    // torshear gap CASE.prm --one-run MODEL EFFECT VALUE: one DEM run of
    // the diagnosis into its cache (what 'parallel runs' starts as children)
    const bool one_run = args.size() == 5 && args[1] == "--one-run";
    if (args.size() != 1 && !one_run)
      throw InputError("usage: torshear gap CASE.prm");
    dealii::ParameterHandler prm;
    gap::GapParameters::declare(prm);
    dem::read_parameter_file(args[0], prm);
    gap::GapParameters p;
    p.parse(prm);
    p.input_directory = directory_of(args[0]);
    // every case is read and checked before anything is written
    const auto screening = load_case(p.input_directory, p.screening_case);
    const auto full = load_case(p.input_directory, p.full_case);
    std::map<std::string, coupling::TorsionCase> others;
    for (const auto &[test, file] : p.heldout_cases)
      others[test] = load_case(p.input_directory, file);
    if (one_run)
      {
        double value = 0.0;
        try
          {
            value = std::stod(args[4]);
          }
        catch (const std::exception &)
          {
            throw InputError("--one-run: value '" + args[4] +
                             "' is not a number.");
          }
        gap::run_one_gap_run(p, screening, full, args[2], args[3], value,
                             std::cout);
        if (args[2] == "full" && args[3] == "none")
          main_job_analysis(full);
        return 0;
      }
    const std::string self =
      std::filesystem::read_symlink("/proc/self/exe").string();
    const std::string prm_file = args[0];
    const gap::GapChildCommand child =
      [self, prm_file](const std::string &model, const std::string &effect,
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
} // namespace torshear::apps
