// The shared pieces of the subcommands' parsers: range validators that name
// the value and the allowed range, and the subcommand's help layout.
#include "apps/command.h"

#include <cstdlib>

namespace torshear::apps
{
  CLI::Validator integer_in(const long lo, const long hi,
                            const std::string &meaning)
  {
    const std::string range =
      "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    return CLI::Validator(
      [lo, hi, range, meaning](std::string &v) -> std::string {
        char *end = nullptr;
        const long n = std::strtol(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || n < lo || n > hi)
          return "value '" + v +
                 "' is outside the allowed range: an integer in " + range +
                 " (" + meaning + ")";
        return std::string();
      },
      "INT in " + range);
  }

  CLI::Validator non_negative(const std::string &unit)
  {
    return CLI::Validator(
      [unit](std::string &v) -> std::string {
        char *end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !(x >= 0.0))
          return "value '" + v + "' [" + unit +
                 "] is outside the allowed range [0, inf)";
        return std::string();
      },
      "REAL >= 0 [" + unit + "]");
  }

  CLI::App *add_subcommand(CLI::App &front, const std::string &name,
                           const std::string &summary,
                           const std::string &example)
  {
    CLI::App *c = front.add_subcommand(name, summary);
    c->footer("example:\n  " + example);
    return c;
  }

  void add_case_file(CLI::App &command, std::string &file,
                     const std::string &meaning, const std::string &name)
  {
    command.add_option(name, file, meaning)->required()->type_name("FILE");
  }
} // namespace torshear::apps
