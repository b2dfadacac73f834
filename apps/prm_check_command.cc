// torshear prm-check CASE.prm: parse and validate every module the file
// uses (dem, specimen, torsional test, curves, continuum, gap diagnosis with
// the cases it names); write nothing; exit 0, or 2 with the message.
#include "apps/case_check.h"
#include "apps/commands.h"

#include <iostream>
#include <memory>

namespace torshear::apps
{
  Command add_prm_check_command(CLI::App &front)
  {
    auto file = std::make_shared<std::string>();
    CLI::App *c = add_subcommand(
      front, "prm-check",
      "Parse and validate every module a .prm file uses (dem, specimen, "
      "torsional test, curves, continuum, gap diagnosis with the cases it "
      "names); write nothing; exit 0, or 2 naming the entry.",
      "torshear prm-check examples/g1_ts_test.prm");
    add_case_file(*c, *file, "the file to check");
    return {c,
            [file] {
              // checked before anything is printed: since C++17 the operands
              // of << run left to right, and "ok (" was printed before a
              // rejection's message
              const std::string summary = check_case_file(*file);
              std::cout << *file << ": ok (" << summary << ")\n";
              return 0;
            },
            Distribution::one_rank, false};
  }
} // namespace torshear::apps
