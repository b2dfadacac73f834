// torshear run CASE.prm [--resume | --analyse | --rebuild] [--threads N]:
// the cyclic torsional shear test end to end (coupling/torsion/torsion_run.h): the specimen (built once, then
// taken from its phase-3 checkpoint), the cyclic twist of the cap and glued
// band, G and D per amplitude against the lab, the continuum reference,
// profiles along the height, a report with figures.
#include "apps/commands.h"
#include "apps/script_directory.h"
#include "common/errors.h"
#include "coupling/exchange/specimen_membrane.h"
#include "coupling/torsion/torsion_run.h"
#include "dem/specimen/driver.h"

#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

namespace torshear::apps
{
  namespace
  {
    struct RunArguments
    {
      std::string file;
      bool resume = false, analyse = false, rebuild = false;
      bool accept_not_at_rest = false;
      unsigned int threads = 0;
    };

    int run(const RunArguments &a)
    {
      const auto mode = a.resume  ? coupling::TorsionRunMode::resume :
                        a.analyse ? coupling::TorsionRunMode::analyse :
                                    coupling::TorsionRunMode::fresh;
      const bool rebuild = a.rebuild;
      const unsigned int threads = a.threads;
      dealii::ParameterHandler prm;
      dem::SpecimenParameters sp;
      dem::TorsionTestParameters tp;
      dem::DemParameters base = load_specimen_case(a.file, prm, sp, tp);
      if (threads > 0)
        {
          base.n_threads = threads;
          prm.enter_subsection("dem");
          prm.enter_subsection("simulation");
          prm.set("threads", static_cast<long int>(threads));
          prm.leave_subsection();
          prm.leave_subsection();
        }
      tp.accept_not_at_rest = a.accept_not_at_rest;
      if (rebuild && !tp.specimen_from.empty())
        throw InputError("'--rebuild' builds this case's own specimen, but "
                         "'torsional test/specimen from' = '" +
                         tp.specimen_from + "' twists another case's.");
      std::ostringstream text;
      prm.print_parameters(text, dealii::ParameterHandler::PRM);
      if (rebuild)
        {
          dem::SpecimenRunOptions o; // from phase 1, the old states replaced
          o.parameters_text = text.str();
          o.accept_not_at_rest = a.accept_not_at_rest;
          o.attach_membrane = coupling::specimen_membrane_model();
          dem::run_specimen(base, sp, o, std::cout);
        }
      const std::string report =
        coupling::run_torsion_test(base, sp, tp, text.str(), mode,
                                   apps::script_directory(), std::cout);
      std::cout << "report: " << report << std::endl;
      return 0;
    }
  } // namespace

  Command add_run_command(CLI::App &front)
  {
    auto a = std::make_shared<RunArguments>();
    CLI::App *c = add_subcommand(
      front, "run",
      "The cyclic torsional shear test end to end: the specimen (built once, "
      "then taken from its phase-3 checkpoint), the twist, G and D per "
      "amplitude against the lab, the continuum reference, profiles, a "
      "report with figures.",
      "torshear run examples/g1_ts_test.prm --threads 2");
    add_case_file(*c, a->file,
                  "the test case (dem, specimen, torsional "
                  "test sections)");
    auto *resume = c->add_flag("--resume", a->resume,
                               "continue an interrupted twist from its "
                               "checkpoint");
    auto *analyse =
      c->add_flag("--analyse", a->analyse,
                  "analyse a finished twist again (other harmonics, lab test, "
                  "continuum exponent) without stepping");
    c->add_flag("--rebuild", a->rebuild,
                "build the specimen anew though one exists (a specimen made "
                "from other inputs is refused otherwise)")
      ->excludes(resume)
      ->excludes(analyse);
    resume->excludes(analyse);
    c->add_flag("--accept-not-at-rest", a->accept_not_at_rest,
                "build on and twist a specimen whose preparation ended "
                "still moving (otherwise exit 3)");
    c->add_option("--threads", a->threads,
                  "overrides dem/simulation/threads; the numbers do not "
                  "depend on it")
      ->check(integer_in(1, 256, "threads of this run"))
      ->type_name("N");
    return {c, [a] { return run(*a); }, Distribution::one_rank, true};
  }
} // namespace torshear::apps
