#ifndef TORSHEAR_TESTS_COMMON_CASE_LOADER_H
#define TORSHEAR_TESTS_COMMON_CASE_LOADER_H

#include "dem/dem_parameters.h"

#include <string>

namespace torshear::test_support
{
  /** @brief Absolute path of a file of the source tree. */
  inline std::string source_path(const std::string &relative)
  {
    return std::string(TORSHEAR_SOURCE_DIR) + "/" + relative;
  }

  /** @brief Declares, reads and parses a shipped .prm case. */
  inline dem::DemParameters load_case(const std::string &relative_prm)
  {
    dealii::ParameterHandler prm;
    dem::DemParameters::declare(prm);
    const std::string file = source_path(relative_prm);
    dem::read_parameter_file(file, prm);
    dem::DemParameters p;
    p.parse(prm);
    p.input_directory = file.substr(0, file.find_last_of('/'));
    return p;
  }

  /** @brief Symmetric check |a - b| <= atol + rtol |b|. */
  inline bool close(const double a, const double b, const double rtol,
                    const double atol = 0.0)
  {
    return std::abs(a - b) <= atol + rtol * std::abs(b);
  }
} // namespace torshear::test_support

#endif
