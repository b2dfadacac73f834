#ifndef TORSHEAR_APPS_COMMANDS_H
#define TORSHEAR_APPS_COMMANDS_H

#include "apps/command.h"

#include <string>
#include <vector>

namespace torshear::apps
{
  /**
   * Each adds its subcommand to the front door (apps/torshear.cc): the
   * parser with usage, arguments and an example, and the action, which
   * returns the process exit status (0 ok, 2 bad input, 3 physics).
   */
  Command add_dem_command(CLI::App &front);
  Command add_prm_template_command(CLI::App &front);
  Command add_prm_check_command(CLI::App &front);
  Command add_loops_command(CLI::App &front);
  Command add_curves_command(CLI::App &front);
  Command add_continuum_command(CLI::App &front);
  Command add_measure_command(CLI::App &front);
  Command add_specimen_command(CLI::App &front);
  Command add_run_command(CLI::App &front);
  Command add_gap_command(CLI::App &front);

  /** @brief Directory part of a path ("." if none). */
  std::string directory_of(const std::string &path);
} // namespace torshear::apps

#include "dem/dem_parameters.h"
#include "dem/specimen/parameters.h"
#include "dem/specimen/torsion_test_parameters.h"

namespace torshear::apps
{
  /**
   * @brief Declares, reads, parses and validates the DEM parameters of a
   * .prm file; InputError on any problem.
   */
  dem::DemParameters load_dem_parameters(const std::string &file,
                                         dealii::ParameterHandler &prm);

  /**
   * @brief A specimen or test case: declares dem, specimen and torsional
   * test, reads the file, parses and validates the DEM part, parses the
   * others (InputError on any problem).
   */
  dem::DemParameters load_specimen_case(const std::string &file,
                                        dealii::ParameterHandler &prm,
                                        dem::SpecimenParameters &specimen,
                                        dem::TorsionTestParameters &test);
  /** @brief Declares the parameters of every module (dem, curves). */
  void declare_all_parameters(dealii::ParameterHandler &prm);
} // namespace torshear::apps

#endif
