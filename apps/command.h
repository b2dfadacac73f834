#ifndef TORSHEAR_APPS_COMMAND_H
#define TORSHEAR_APPS_COMMAND_H

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace torshear::apps
{
  /** @brief How a command uses the MPI ranks and the stop signals. */
  enum class Distribution
  {
    one_rank,  ///< runs on one rank (its DEM uses the threads of one process)
    all_ranks, ///< distributes over the ranks it is started on
  };

  /**
   * @brief One subcommand of the front door: its CLI11 parser (usage,
   * arguments, example, in `torshear COMMAND --help`) and what it does with
   * the arguments parsed into it. run() returns the exit status.
   */
  struct Command
  {
    CLI::App *parser = nullptr;
    std::function<int()> run;
    Distribution distribution = Distribution::one_rank;
    /** The command steps a solver here: SIGTERM/SIGINT stop it at a
     * checkpoint. */
    bool stops_at_checkpoint = false;
  };

  /**
   * @brief A validator for an integer option in [lo, hi]; its error names
   * the value and the range ("--threads: value '0' is outside the allowed
   * range: an integer in [1, 256] (threads of this run) [-]").
   */
  CLI::Validator integer_in(long lo, long hi, const std::string &meaning);

  /** @brief A validator for a real number >= 0 in the unit given. */
  CLI::Validator non_negative(const std::string &unit);

  /** @brief The subcommand with its one-line summary and an example. */
  CLI::App *add_subcommand(CLI::App &front, const std::string &name,
                           const std::string &summary,
                           const std::string &example);

  /** @brief The required positional input file (CASE.prm) of a command. */
  void add_case_file(CLI::App &command, std::string &file,
                     const std::string &meaning,
                     const std::string &name = "CASE.prm");
} // namespace torshear::apps

#endif
