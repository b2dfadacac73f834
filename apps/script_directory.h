#ifndef TORSHEAR_APPS_SCRIPT_DIRECTORY_H
#define TORSHEAR_APPS_SCRIPT_DIRECTORY_H

#include <string>

namespace torshear::apps
{
  /**
   * @brief Where the plotting scripts are, in this order: the environment
   * variable TORSHEAR_SCRIPTS (used when set, whatever it holds); an
   * installed tree, <bindir>/../share/torshear/scripts beside the running
   * executable; the source tree the executable was built from.
   */
  std::string script_directory();

  /**
   * @brief Where the example cases are, in the same order: TORSHEAR_EXAMPLES;
   * <bindir>/../share/torshear/examples; the source tree's examples/.
   */
  std::string example_directory();
} // namespace torshear::apps

#endif
