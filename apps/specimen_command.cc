// torshear specimen CASE.prm [--from-phase N | --resume]: the three
// preparation phases of the torsional shear specimen, a checkpoint at the
// end of each, a report of what the study measured.
#include "apps/commands.h"
#include "common/errors.h"
#include "coupling/exchange/specimen_membrane.h"
#include "dem/dem_parameters.h"
#include "dem/specimen/driver.h"
#include "dem/specimen/parameters.h"

#include <iostream>
#include <memory>
#include <sstream>

namespace torshear::apps
{
  namespace
  {
    struct SpecimenArguments
    {
      std::string file;
      unsigned int from_phase = 1;
      bool resume = false;
      bool accept_not_at_rest = false;
    };

    int run(const SpecimenArguments &a)
    {
      dealii::ParameterHandler prm;
      dem::SpecimenParameters sp;
      dem::TorsionTestParameters tp; // declared so that a test case builds
      const dem::DemParameters base = load_specimen_case(a.file, prm, sp, tp);
      std::ostringstream text;
      prm.print_parameters(text, dealii::ParameterHandler::PRM);
      dem::SpecimenRunOptions options;
      options.from_phase = a.from_phase;
      options.resume = a.resume;
      options.accept_not_at_rest = a.accept_not_at_rest;
      options.parameters_text = text.str();
      options.attach_membrane = coupling::specimen_membrane_model();
      dem::run_specimen(base, sp, options, std::cout);
      std::cout << "report: " << base.output_directory << "/specimen_report.md"
                << std::endl;
      return 0;
    }
  } // namespace

  Command add_specimen_command(CLI::App &front)
  {
    auto a = std::make_shared<SpecimenArguments>();
    CLI::App *c = add_subcommand(
      front, "specimen",
      "Build the torsional shear specimen: deposition, seating of the cap, "
      "confinement (phases 1-3), a checkpoint after each and a report.",
      "torshear specimen examples/g1_ts_test.prm --from-phase 3");
    add_case_file(*c, a->file, "the specimen or test case");
    auto *from = c->add_option("--from-phase", a->from_phase,
                               "run again from this phase, on the previous "
                               "phase's checkpoint")
                   ->check(integer_in(1, 3, "specimen phase"))
                   ->type_name("N");
    c->add_flag("--resume", a->resume,
                "continue an interrupted phase from its checkpoint")
      ->excludes(from);
    c->add_flag("--accept-not-at-rest", a->accept_not_at_rest,
                "take a stage that ends at its max time still moving as "
                "built (otherwise exit 3, its state kept for inspection)");
    return {c, [a] { return run(*a); }, Distribution::one_rank, true};
  }
} // namespace torshear::apps
