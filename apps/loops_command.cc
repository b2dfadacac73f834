// torshear loops SERIES.csv [--detrend none|mean|linear] [--lead-in T]:
// one CSV row per complete cycle: cycle,gamma_amplitude,G,D (-, Pa, -).
#include "apps/commands.h"
#include "coupling/analysis/hysteresis_loops.h"

#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace torshear::apps
{
  namespace
  {
    struct LoopsArguments
    {
      std::string file;
      coupling::LoopOptions options;
    };

    int run(const LoopsArguments &a)
    {
      const auto cycles =
        coupling::analyse_loops(coupling::read_loop_csv(a.file), a.options);
      std::ostringstream out; // printed only when everything succeeded
      out.precision(10);
      out << "cycle,gamma_amplitude,G,D\n";
      for (const auto &c : cycles)
        out << c.cycle << ',' << c.gamma_amplitude << ',' << c.secant_modulus
            << ',' << c.damping_ratio << '\n';
      std::cout << out.str();
      return 0;
    }
  } // namespace

  Command add_loops_command(CLI::App &front)
  {
    auto a = std::make_shared<LoopsArguments>();
    CLI::App *c = add_subcommand(
      front, "loops",
      "G and D per complete cycle of a time,gamma,tau record (s, -, Pa), "
      "between up-crossings of the strain (docs/theory/"
      "hysteresis_analysis.md); CSV on standard output.",
      "torshear loops examples/curves_data/masing_loops_1e-2pc.csv "
      "--detrend linear");
    add_case_file(*c, a->file, "the record: a CSV with columns time,gamma,tau",
                  "SERIES.csv");
    const std::map<std::string, coupling::Detrend> detrends{
      {"none", coupling::Detrend::none},
      {"mean", coupling::Detrend::mean},
      {"linear", coupling::Detrend::linear}};
    c->add_option("--detrend", a->options.detrend,
                  "offset and drift removal: none, mean (of the lead-in, as "
                  "the apparatus does) or linear (a line in time off both "
                  "signals)")
      ->transform(
        CLI::CheckedTransformer(detrends, CLI::ignore_case).description(""))
      ->type_name("none|mean|linear")
      ->default_str("mean");
    c->add_option("--lead-in", a->options.lead_in,
                  "lead-in duration whose mean is removed; 0: the whole "
                  "record [s]")
      ->type_name("SECONDS")
      ->check(non_negative("s"))
      ->capture_default_str();
    return {c, [a] { return run(*a); }, Distribution::one_rank, false};
  }
} // namespace torshear::apps
