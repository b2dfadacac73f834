#ifndef TORSHEAR_APPS_CASE_CHECK_H
#define TORSHEAR_APPS_CASE_CHECK_H

#include <string>

namespace torshear::apps
{
  /**
   * @brief Parses and validates every module a .prm file uses (dem, with
   * its particles and time step; specimen; torsional test; curves;
   * continuum; gap diagnosis with the cases it names) and writes nothing.
   * Returns a one-line summary; InputError naming the file, line or entry
   * on any problem.
   */
  std::string check_case_file(const std::string &file);
} // namespace torshear::apps

#endif
