// torshear run CASE.prm [--resume | --analyse]: the cyclic torsional shear
// test end to end (coupling/torsion_run.h): the specimen (built once, then
// taken from its phase-3 checkpoint), the cyclic twist of the cap and glued
// band, G and D per amplitude against the lab, the continuum reference,
// profiles along the height, a report with figures.
#include "apps/commands.h"
#include "coupling/torsion_run.h"
#include "dem/errors.h"

#include <iostream>
#include <sstream>

namespace torshear::apps
{
  int run_command(const std::vector<std::string> &args)
  {
    const std::string usage =
      "usage: torshear run CASE.prm [--resume | --analyse]";
    if (args.empty() || args.size() > 2 ||
        (args.size() == 2 && args[1] != "--resume" && args[1] != "--analyse"))
      throw InputError(usage);
    // --analyse: the analysis and report of a finished twist again (other
    // harmonics, lab test, continuum exponent), without stepping
    const auto mode = args.size() == 1     ? coupling::TorsionRunMode::fresh :
                      args[1] == "--resume" ? coupling::TorsionRunMode::resume :
                                              coupling::TorsionRunMode::analyse;
    dealii::ParameterHandler prm;
    dem::SpecimenParameters sp;
    dem::TorsionTestParameters tp;
    const dem::DemParameters base = load_specimen_case(args[0], prm, sp, tp);
    std::ostringstream text;
    prm.print_parameters(text, dealii::ParameterHandler::PRM);
    const std::string report = coupling::run_torsion_test(
      base, sp, tp, text.str(), mode, TORSHEAR_SCRIPT_DIR, std::cout);
    std::cout << "report: " << report << std::endl;
    return 0;
  }
} // namespace torshear::apps
