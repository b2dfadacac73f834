#include "coupling/gap/report.h"

#include "common/errors.h"
#include "common/version.h"
#include "coupling/gap/report_sections.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace torshear::gap
{
  namespace internal
  {
    // The title, the models and the cost.
    void write_opening(const GapResults &results, const std::string &,
                       std::ostringstream &md)
    {
      md << "# Sim-to-real gap diagnosis\n\n"
         << "Made by " << build_provenance() << "; each DEM run in a child "
         << "process of 1 thread, up to " << results.parameters.parallel_runs
         << " side by side, 1 MPI rank (a run's numbers do not depend on "
            "the threads).\n\n"
         << "Models: the **full** specimen (" << results.n_soil_full
         << " soil spheres) is the baseline of the lab comparison; the "
            "**screening** model ("
         << results.n_soil_screening
         << " soil spheres) measured every candidate's response "
         << how_to_read("models") << ".\n\n"
         << "Cost: " << runs(results.runs_side_by_side)
         << " side by side in child "
            "processes ("
         << format_value(results.seconds_side_by_side, 4)
         << " s wall-clock), then " << runs(results.runs_screening)
         << " of the screening model ("
         << format_value(results.seconds_screening, 4) << " s) and "
         << runs(results.runs_full) << " of the full specimen ("
         << format_value(results.seconds_full, 4)
         << " s) in this "
            "process; "
         << format_value(results.seconds_total, 4)
         << " s in all in this invocation (runs "
            "finished before are reused).\n\n";
    }

    // The baselines side by side; screening against full.
    void write_baselines(const GapResults &results, const std::string &,
                         std::ostringstream &md)
    {
      const auto &bands = results.bands;
      md
        << "## Baselines\n\n| amplitude | screening gamma [%] | G [MPa] | D [%] | "
           "full gamma [%] | G [MPa] | D [%] |\n|---|---|---|---|---|---|---|\n";
      for (std::size_t i = 0; i < results.full_baseline.modulus.size(); ++i)
        md << "| " << i + 1 << " | "
           << format_value(results.screening_baseline.gamma_percent[i]) << " | "
           << format_value(1e-6 * results.screening_baseline.modulus[i], 4)
           << " | "
           << format_value(results.screening_baseline.damping_percent[i])
           << " | " << format_value(results.full_baseline.gamma_percent[i])
           << " | " << format_value(1e-6 * results.full_baseline.modulus[i], 4)
           << " | " << format_value(results.full_baseline.damping_percent[i])
           << " |\n";
      {
        // screening against full on the baseline, in units of the noise floor
        TargetCurve t;
        t.gamma_percent = results.full_baseline.gamma_percent;
        t.modulus = results.full_baseline.modulus;
        t.damping_percent = results.full_baseline.damping_percent;
        const Gap g =
          gap_between(results.screening_baseline, t, results.noise, bands);
        md << "\nScreening against full (noise floor of the real data): "
              "normalised RMS "
           << format_value(normalised_rms(g)) << " over " << g.n
           << " residuals, " << (g.significant() ? "**outside**" : "inside")
           << " the noise floor. Per term: ";
        for (const auto &t2 : g.terms)
          if (t2.n > 0)
            md << t2.quantity << " " << t2.band << " "
               << (t2.quantity != "D" ?
                     format_value(100 * (std::exp(t2.mean_residual) - 1), 3) +
                       " %" :
                     format_value(t2.mean_residual, 3) + " pp")
               << "; ";
        md << "\n" << how_to_read("baselines") << "\n\n";
      }
    }

    // The curves of the figures (curves.csv).
    void write_figure_curves(const GapResults &results, const std::string &out,
                             std::ostringstream &md)
    {
      {
        std::ofstream csv(out + "/curves.csv");
        csv << "label,kind,gamma_percent,G,D\n";
        for (const auto &t : results.fit_targets)
          write_curve(csv, t.label, "lab_fit", t.gamma_percent, t.modulus,
                      t.damping_percent);
        for (const auto &t : results.heldout_targets)
          write_curve(csv, t.label, "lab_heldout", t.gamma_percent, t.modulus,
                      t.damping_percent);
        const auto &b = results.full_baseline;
        write_curve(csv, "full baseline", "model", b.gamma_percent, b.modulus,
                    b.damping_percent);
        const auto a = emulate(results.full, results.diagnosis.attributed);
        write_curve(csv,
                    "full + " + settings_text(results.diagnosis.attributed) +
                      " (emulated)",
                    "model", a.gamma_percent, a.modulus, a.damping_percent);
        if (results.has_confirmed)
          write_curve(csv,
                      "full + " + settings_text(results.confirmed_settings) +
                        " (run)",
                      "model", results.confirmed_curve.gamma_percent,
                      results.confirmed_curve.modulus,
                      results.confirmed_curve.damping_percent);
      }
      md << "Figures: `gap_curves.png` (G and D: lab, baseline, attributed), "
            "`responses.png` (each candidate's change of the screening model), "
            "`confusion.png`.\n";
    }

  } // namespace internal

  std::string write_gap_report(const GapResults &results,
                               const std::string &script_directory)
  {
    using namespace internal;
    namespace fs = std::filesystem;
    const std::string out = results.parameters.output_directory;
    fs::create_directories(out);
    std::ostringstream md;
    write_opening(results, out, md);
    write_baselines(results, out, md);
    write_noise_floor(results, out, md);
    write_where(results, out, md);
    write_which(results, out, md);
    write_how_far(results, out, md);
    write_responses(results, out, md);
    write_quality(results, out, md);
    if (!results.twins.empty())
      write_twins(results, out, md);
    write_figure_curves(results, out, md);
    const std::string report = out + "/report.md";
    std::ofstream(report) << md.str();
    const std::string python =
      fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string command =
      python + " \"" + script_directory + "/plot_gap.py\" \"" + out + "\"";
    if (std::system(command.c_str()) != 0)
      throw InputError("the plot script failed: " + command);
    return report;
  }
} // namespace torshear::gap
