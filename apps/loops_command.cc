// torshear loops SERIES.csv [--detrend none|mean|linear] [--lead-in T]:
// one CSV row per complete cycle: cycle,gamma_amplitude,G,D (-, Pa, -).
#include "apps/commands.h"
#include "common/errors.h"
#include "coupling/analysis/hysteresis_loops.h"

#include <iostream>
#include <sstream>

namespace torshear::apps
{
  int loops_command(const std::vector<std::string> &args)
  {
    const std::string usage =
      "usage: torshear loops SERIES.csv [--detrend none|mean|linear] "
      "[--lead-in SECONDS]";
    if (args.empty())
      throw InputError(usage);
    coupling::LoopOptions options;
    for (std::size_t k = 1; k < args.size(); ++k)
      {
        if (args[k] == "--detrend" && k + 1 < args.size())
          {
            options.detrend = args[++k];
            if (options.detrend != "none" && options.detrend != "mean" &&
                options.detrend != "linear")
              throw InputError("'--detrend' = " + options.detrend +
                               " is not one of {none, mean, linear}.");
          }
        else if (args[k] == "--lead-in" && k + 1 < args.size())
          {
            char *end = nullptr;
            options.lead_in = std::strtod(args[++k].c_str(), &end);
            if (*end != '\0' || !(options.lead_in >= 0.0))
              throw InputError("'--lead-in' = " + args[k] +
                               " [s] is outside the allowed range [0, inf).");
          }
        else
          throw InputError("unknown argument '" + args[k] + "'. " + usage);
      }
    const auto cycles =
      coupling::analyse_loops(coupling::read_loop_csv(args[0]), options);
    std::ostringstream out; // printed only when everything succeeded
    out.precision(10);
    out << "cycle,gamma_amplitude,G,D\n";
    for (const auto &c : cycles)
      out << c.cycle << ',' << c.gamma_amplitude << ',' << c.secant_modulus
          << ',' << c.damping_ratio << '\n';
    std::cout << out.str();
    return 0;
  }
} // namespace torshear::apps
