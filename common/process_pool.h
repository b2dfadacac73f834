#ifndef TORSHEAR_COMMON_PROCESS_POOL_H
#define TORSHEAR_COMMON_PROCESS_POOL_H

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace torshear
{
  /** @brief One program to run as its own process. */
  struct ChildJob
  {
    std::string label;             ///< for the progress lines
    std::vector<std::string> argv; ///< argv[0] is the executable's path
    std::string log_file;          ///< its stdout and stderr (appended)
    /// index of a job that must have finished successfully before this one
    /// starts (-1: none); if it failed, this one is not started (-1)
    int after = -1;
  };

  /**
   * @brief Runs the jobs as child processes, at most `parallel` at a time,
   * in the order given (put the longest first; a job waiting for its
   * `after` lets later ones pass), each with the parent's
   * environment plus `environment` (e.g. OMP_NUM_THREADS=1), and waits for
   * all of them. Prints a line per finished job with its time and an ETA.
   * Returns each job's exit status (-1: could not be started or ended by a
   * signal). Never throws for a failing child: the caller decides.
   */
  std::vector<int>
  run_process_pool(const std::vector<ChildJob> &jobs, unsigned int parallel,
                   const std::map<std::string, std::string> &environment,
                   std::ostream &log);
} // namespace torshear

#endif
