// torshear specimen CASE.prm [--from-phase N | --resume]: the three
// preparation phases of the torsional shear specimen, a checkpoint at the
// end of each, a report of what the study measured.
#include "apps/commands.h"
#include "common/errors.h"
#include "dem/dem_parameters.h"
#include "dem/specimen/driver.h"
#include "dem/specimen/parameters.h"

#include <iostream>
#include <sstream>

namespace torshear::apps
{
  namespace
  {
    unsigned int parse_phase(const std::string &v)
    {
      if (v != "1" && v != "2" && v != "3")
        throw InputError("'--from-phase' = " + v +
                         " is outside the allowed range {1, 2, 3}.");
      return static_cast<unsigned int>(std::stoul(v));
    }
  } // namespace

  int specimen_command(const std::vector<std::string> &args)
  {
    const std::string usage =
      "usage: torshear specimen CASE.prm [--from-phase N | --resume]";
    if (args.empty() || args.size() > 3)
      throw InputError(usage);
    unsigned int from_phase = 1;
    bool resume = false;
    for (std::size_t k = 1; k < args.size(); ++k)
      if (args[k] == "--from-phase" && k + 1 < args.size())
        from_phase = parse_phase(args[++k]);
      else if (args[k] == "--resume" && !resume && from_phase == 1)
        resume = true;
      else
        throw InputError("unexpected argument '" + args[k] + "'. " + usage);
    if (resume && from_phase != 1)
      throw InputError("'--resume' and '--from-phase' exclude each other. " +
                       usage);

    dealii::ParameterHandler prm;
    dem::SpecimenParameters sp;
    dem::TorsionTestParameters tp; // declared so that a test case builds too
    const dem::DemParameters base = load_specimen_case(args[0], prm, sp, tp);
    std::ostringstream text;
    prm.print_parameters(text, dealii::ParameterHandler::PRM);
    dem::SpecimenRunOptions options;
    options.from_phase = from_phase;
    options.resume = resume;
    options.parameters_text = text.str();
    dem::run_specimen(base, sp, options, std::cout);
    std::cout << "report: " << base.output_directory << "/specimen_report.md"
              << std::endl;
    return 0;
  }
} // namespace torshear::apps
