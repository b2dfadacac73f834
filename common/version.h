#ifndef TORSHEAR_COMMON_VERSION_H
#define TORSHEAR_COMMON_VERSION_H

#include <string>

namespace torshear
{
  /** @brief The project version of CMakeLists.txt ("0.1.0"). */
  const char *version();

  /** @brief `git describe --always --dirty` of the source at configure time. */
  const char *git_commit();

  /** @brief Build type and the compiler flags that change the numbers. */
  const char *build_flags();

  /**
   * @brief "torshear 0.1.0, commit 2623625, Release (-O3 -march=native),
   * 2 threads, 1 MPI rank": what made an output, for the head of
   * parameters_used.prm and of the reports. `threads` 0: all cores.
   */
  std::string provenance(unsigned int threads, unsigned int mpi_ranks = 1);

  /** @brief "torshear 0.1.0, commit 2623625, Release -O3 -march=native". */
  std::string build_provenance();
} // namespace torshear

#endif
