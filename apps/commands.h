#ifndef TORSHEAR_APPS_COMMANDS_H
#define TORSHEAR_APPS_COMMANDS_H

#include <string>
#include <vector>

namespace torshear::apps
{
  /** Each returns the process exit status (0 ok, 2 bad input). */
  int dem_command(const std::vector<std::string> &args);
  int prm_template_command(const std::vector<std::string> &args);
  int prm_check_command(const std::vector<std::string> &args);
  int loops_command(const std::vector<std::string> &args);
  int curves_command(const std::vector<std::string> &args);
  int continuum_command(const std::vector<std::string> &args);
  int measure_command(const std::vector<std::string> &args);
  int specimen_command(const std::vector<std::string> &args);
  int run_command(const std::vector<std::string> &args);
  int gap_command(const std::vector<std::string> &args);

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
