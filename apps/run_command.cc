// torshear run CASE.prm [--resume | --analyse | --rebuild] [--threads N]: the
// cyclic torsional shear
// test end to end (coupling/torsion/torsion_run.h): the specimen (built once, then
// taken from its phase-3 checkpoint), the cyclic twist of the cap and glued
// band, G and D per amplitude against the lab, the continuum reference,
// profiles along the height, a report with figures.
#include "apps/commands.h"
#include "apps/script_directory.h"
#include "common/errors.h"
#include "coupling/torsion/torsion_run.h"
#include "dem/specimen/driver.h"

#include <cstdlib>
#include <iostream>
#include <sstream>

namespace torshear::apps
{
  int run_command(const std::vector<std::string> &args)
  {
    const std::string usage = "usage: torshear run CASE.prm [--resume | "
                              "--analyse | --rebuild] [--threads N]";
    if (args.empty())
      throw InputError(usage);
    // --analyse: the analysis and report of a finished twist again (other
    // harmonics, lab test, continuum exponent), without stepping.
    // --threads N overrides dem/simulation/threads (the numbers do not
    // depend on it: 'force partitions'), e.g. for runs side by side.
    // --rebuild: the specimen built again, though one exists (a specimen
    // made from other inputs is refused otherwise, naming the entries)
    auto mode = coupling::TorsionRunMode::fresh;
    bool rebuild = false;
    unsigned int threads = 0;
    for (std::size_t k = 1; k < args.size(); ++k)
      if (args[k] == "--resume" && mode == coupling::TorsionRunMode::fresh)
        mode = coupling::TorsionRunMode::resume;
      else if (args[k] == "--analyse" &&
               mode == coupling::TorsionRunMode::fresh)
        mode = coupling::TorsionRunMode::analyse;
      else if (args[k] == "--rebuild" && !rebuild)
        rebuild = true;
      else if (args[k] == "--threads" && threads == 0 && k + 1 < args.size())
        {
          const std::string &v = args[++k];
          char *end = nullptr;
          const long n = std::strtol(v.c_str(), &end, 10);
          if (v.empty() || *end != '\0' || n < 1 || n > 256)
            throw InputError("'--threads' = '" + v +
                             "' is outside the allowed range: an integer in "
                             "[1, 256] (threads of this run) [-].");
          threads = static_cast<unsigned int>(n);
        }
      else
        throw InputError(usage);
    dealii::ParameterHandler prm;
    dem::SpecimenParameters sp;
    dem::TorsionTestParameters tp;
    dem::DemParameters base = load_specimen_case(args[0], prm, sp, tp);
    if (threads > 0)
      {
        base.n_threads = threads;
        prm.enter_subsection("dem");
        prm.enter_subsection("simulation");
        prm.set("threads", static_cast<long int>(threads));
        prm.leave_subsection();
        prm.leave_subsection();
      }
    if (rebuild && mode != coupling::TorsionRunMode::fresh)
      throw InputError("'--rebuild' builds the specimen and twists it anew: "
                       "not with --resume or --analyse.\n" +
                       usage);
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
        dem::run_specimen(base, sp, o, std::cout);
      }
    const std::string report =
      coupling::run_torsion_test(base, sp, tp, text.str(), mode,
                                 apps::script_directory(), std::cout);
    std::cout << "report: " << report << std::endl;
    return 0;
  }
} // namespace torshear::apps
