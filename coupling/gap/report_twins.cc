#include "coupling/gap/report_sections.h"

#include "common/errors.h"
#include "common/report_format.h"
#include "coupling/analysis/profile_metrics.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace torshear::gap::internal
{
  namespace fs = std::filesystem;

  namespace
  {
    // how the twins are made and fitted
    void twin_method(const GapResults &results, std::ostringstream &md)
    {
      md << "## 4. Proof on withheld effects (twin experiments, screening "
            "model)\n\nTruth: the screening model with one effect at "
         << format_value(results.parameters.twin_planted_fraction, 3)
         << (results.parameters.twin_planted_from == PlantedFrom::baseline ?
               " of the way from its baseline to the farther end of its "
               "range" :
               " of its range from the low end")
         << "; noise drawn at "
         << (results.parameters.twin_drawn_noise == TwinDrawnNoise::lab_spread ?
               "the lab's spread" :
               "the twins' floor")
         << ", "
         << (results.parameters.twin_fit_noise == FitFloor::by_level ?
               "fits ranked by -2 ln L" :
               "fits ranked by chi2")
         << ", " << results.parameters.twin_noise_draws
         << " draws per case (seed " << results.parameters.twin_noise_seed
         << "); held-out amplitudes: ";
      for (const double a : results.parameters.twin_heldout_amplitudes)
        md << a << " % ";
      if (!results.twin_conditions.empty())
        {
          md << "; fitting data at the screening case's own confinement "
                "and at";
          for (const auto &L : results.twin_conditions)
            md << " " << L.model.substr(L.model.find(' ') + 1);
          md << ", emulated fits dividing by "
             << (results.parameters.twin_confinement_floor ==
                       ConfinementFloor::own &&
                     results.twin_floor_from_emulation ?
                   "each confinement's own emulation error" :
                   "the first confinement's emulation error");
        }
      md << " " << how_to_read("twins") << ".";
    }

    // every twin's answer (twins.csv)
    void twin_table(const GapResults &results, const std::string &out,
                    std::ostringstream &md)
    {
      std::ofstream csv(out + "/twins.csv");
      csv << "# planted value (not told to the diagnosis) and its answer; "
             "held-out chi2 against the noise-free truth\nplanted,"
             "planted_value,noise_seed,found,found_value,low95,high95,"
             "detectable,heldout_chi2_before,heldout_chi2_after,recovered\n";
      md
        << "\n\n"
           "| planted | value | noise seed | found | fitted | 95 % range | planted gap "
           "significant | recovered (held out) |\n|---|---|---|---|---|---|---|---|\n";
      for (const auto &o : results.twins)
        {
          md << "| " << o.planted << " | "
             << (o.planted == "none" ? std::string("-") :
                                       format_value(o.planted_value, 4))
             << " | " << o.noise_seed << " | " << o.found << " | "
             << (o.found == "none" ? std::string("-") :
                                     format_value(o.found_value, 4))
             << " | "
             << (o.found == "none" ?
                   std::string("-") :
                   format_value(o.low, 3) + " - " + format_value(o.high, 3))
             << " | " << yes(o.detectable) << " | "
             << (o.planted == "none" ?
                   std::string("-") :
                   format_value(100 * o.recovered, 3) + " %")
             << " |\n";
          csv << '"' << o.planted << "\"," << o.planted_value << ','
              << o.noise_seed << ",\"" << o.found << "\"," << o.found_value
              << ',' << o.low << ',' << o.high << ',' << o.detectable << ','
              << o.heldout_before << ',' << o.heldout_after << ','
              << o.recovered << '\n';
        }
    }

    // the confusion matrix (confusion.csv)
    void confusion_table(const GapResults &results, const std::string &out,
                         std::ostringstream &md)
    {
      const auto &m = results.confusion;
      std::ofstream cm(out + "/confusion.csv");
      cm << "planted \\ found";
      md << "\nConfusion matrix (rows planted, columns found):\n\n| planted "
            "\\ found |";
      for (const auto &l : m.labels)
        {
          cm << ",\"" << l << '"';
          md << " " << l << " |";
        }
      cm << '\n';
      md << "\n|---|";
      for (std::size_t k = 0; k < m.labels.size(); ++k)
        md << "---|";
      md << "\n";
      for (std::size_t r = 0; r < m.labels.size(); ++r)
        {
          cm << '"' << m.labels[r] << '"';
          md << "| " << m.labels[r] << " |";
          for (const auto c : m.counts[r])
            {
              cm << ',' << c;
              md << " " << c << " |";
            }
          cm << '\n';
          md << "\n";
        }
    }

    // the counts against the targets
    void twin_summary(const GapResults &results, std::ostringstream &md)
    {
      const auto &m = results.confusion;
      unsigned int n_rec = 0, n_det = 0;
      for (const auto &o : results.twins)
        if (o.planted != "none" && o.found == o.planted)
          {
            ++n_det;
            n_rec += o.recovered >= 0.7;
          }
      md << "\nPlanted effect ranked first in " << m.n_correct << " of "
         << m.n_twins << " twins ("
         << format_value(100.0 * m.n_correct / std::max(1u, m.n_twins), 3)
         << " %, target >= 80 %); null twin: no significant gap in "
         << m.n_null - m.n_null_gap << " of " << m.n_null << " draws"
         << (m.null_clean ? "" : " (5 % false alarms expected)")
         << "; recovered >= 70 % on held-out amplitudes in " << n_rec << " of "
         << n_det
         << " correctly named twins. `twins.csv` keeps every planted "
            "value and answer.\n\n";
    }
  } // namespace

  void write_twins(const GapResults &results, const std::string &out,
                   std::ostringstream &md)
  {
    twin_method(results, md);
    twin_table(results, out, md);
    confusion_table(results, out, md);
    twin_summary(results, md);
    write_identifiability(results, out, md);
  }

  // what the fitting amplitudes can tell apart, before noise, beside what
  // the twins found under noise
  namespace
  {
    // one twin case's row of the table and its rows of identifiability.csv
    void identifiability_rows(const GapResults &results,
                              const Identifiability &id, std::ostringstream &md,
                              std::ofstream &csv)
    {
      unsigned int k = 0, n = 0;
      for (const auto &o : results.twins)
        if (o.planted == id.planted)
          {
            ++n;
            k += o.found == o.planted;
          }
      const RivalFit r = id.nearest();
      const double predicted = n * id.p_detect * id.p_fit * r.p_beaten;
      md << "| " << id.planted << " | "
         << (id.planted == "none" ? std::string("-") :
                                    format_value(id.value, 4))
         << " | " << format_value(id.chi2_baseline, 3) << " (" << id.n << ", "
         << format_value(id.threshold, 3) << ") | "
         << format_value(id.p_detect, 2) << " | "
         << (r.effect.empty() ? std::string("-") :
                                format_value(id.fit_gain, 3) + " (" +
                                  format_value(id.p_fit, 2) + ")")
         << " | "
         << (r.effect.empty() ? std::string("-") :
                                r.effect + " " + format_value(r.value, 3))
         << " | "
         << (r.effect.empty() ? std::string("-") : format_value(r.delta, 3))
         << " | "
         << (r.effect.empty() ? std::string("-") : format_value(r.p_beaten, 2))
         << " | "
         << (r.effect.empty() ?
               std::string("-") :
               (predicted < 0.005 ? std::string("0") :
                                    format_value(predicted, 2)) +
                 " of " + std::to_string(n))
         << " | " << k << " of " << n << " |\n";
      if (id.rivals.empty())
        csv << '"' << id.planted << "\"," << id.value << ',' << id.n << ','
            << id.chi2_baseline << ',' << id.threshold << ',' << id.p_detect
            << ",0,\"\",0,0,0,0," << id.noise_ratio << ",0,0\n";
      for (const auto &rv : id.rivals)
        csv << '"' << id.planted << "\"," << id.value << ',' << id.n << ','
            << id.chi2_baseline << ',' << id.threshold << ',' << id.p_detect
            << ',' << id.chi2_self << ",\"" << rv.effect << "\"," << rv.value
            << ',' << rv.chi2 << ',' << rv.delta << ',' << rv.p_beaten << ','
            << id.noise_ratio << ',' << id.fit_gain << ',' << id.p_fit << '\n';
    }
  } // namespace

  void write_identifiability(const GapResults &results, const std::string &out,
                             std::ostringstream &md)
  {
    std::ofstream csv(out + "/identifiability.csv");
    csv << "# noise-free chi2 on the twins' fitting amplitudes; p_detect: "
           "P(noisy baseline chi2 > threshold); p_beaten: P(the planted "
           "effect's fit beats the rival's); noise_ratio: RMS of the drawn "
           "noise's SD over the floor's; fit_gain, p_fit: the planted "
           "effect's gain on the baseline (chi2, or by level the "
           "likelihood ratio, -2 ln L of the exact baseline minus the "
           "fit's) and P(gain > 3.84)\nplanted,"
           "planted_value,n,chi2_baseline,threshold,p_detect,chi2_self,rival,"
           "rival_value,rival_chi2,delta_chi2,p_beaten,noise_ratio,fit_gain,"
           "p_fit\n";
    const bool by_level =
      results.parameters.twin_fit_noise == FitFloor::by_level;
    md << "### What the data can tell apart (noise-free)\n\nFor each "
          "twin case: the baseline against the noise-free truth and every "
          "other candidate fitted alone to it; delta: its "
       << (by_level ? "-2 ln L" : "chi2")
       << " above the planted effect's own fit; s: the drawn noise's SD "
          "over the twins' floor "
       << how_to_read("what-the-data-can-tell-apart")
       << ".\n\n"
          "| planted | value | chi2 baseline (n, threshold) | P(detect) | "
          "its fit's gain (P > 3.84) | nearest rival (fitted) | delta | "
          "P(planted beats it) | predicted first | found first under noise "
          "|\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto &id : results.identifiability)
      identifiability_rows(results, id, md, csv);
    md << "\n`identifiability.csv` has every rival.\n\n";
  }

  // the quality gate: every run's worst amplitude, and what was dropped
  void write_quality(const GapResults &results, const std::string &out,
                     std::ostringstream &md)
  {
    if (results.quality.empty())
      return;
    std::ofstream csv(out + "/quality.csv");
    csv << "# torque unsteadiness per amplitude of every run: RMS off a "
           "steady periodic loop over the fundamental's amplitude [-]; "
           "dropped = left out of the response library\nrun,"
           "amplitude_percent,unsteadiness,dropped\n";
    std::vector<std::string> runs;
    for (const auto &q : results.quality)
      {
        csv << q.run << ',' << q.amplitude_percent << ',' << q.unsteadiness
            << ',' << (q.dropped ? 1 : 0) << '\n';
        if (std::find(runs.begin(), runs.end(), q.run) == runs.end())
          runs.push_back(q.run);
      }
    md << "## Quality gate on the runs\n\nTorque unsteadiness: the RMS of "
          "the torque off a steady periodic loop (offset, drift, 7 "
          "harmonics) over the analysed cycles, over the fundamental's "
          "amplitude. An effect run's amplitude above "
       << format_value(results.parameters.unsteadiness_limit, 3)
       << " is dropped from the response library (the packing rearranged "
          "during it; the emulator brackets that value with its "
          "neighbours); baselines and other packings are kept and shown. "
          "Every reading: quality.csv.\n\n| run | worst amplitude [%] | "
          "unsteadiness | dropped amplitudes [%] |\n|---|---|---|---|\n";
    unsigned int n_dropped = 0;
    for (const auto &run : runs)
      {
        double worst = -1.0, at = NAN;
        std::string dropped;
        for (const auto &q : results.quality)
          if (q.run == run)
            {
              if (std::isfinite(q.unsteadiness) && q.unsteadiness > worst)
                {
                  worst = q.unsteadiness;
                  at = q.amplitude_percent;
                }
              if (q.dropped)
                {
                  dropped += (dropped.empty() ? "" : ", ") +
                             format_value(q.amplitude_percent, 2);
                  ++n_dropped;
                }
            }
        md << "| " << run << " | " << format_value(at, 2) << " | "
           << format_value(worst, 3) << " | "
           << (dropped.empty() ? "-" : "**" + dropped + "**") << " |\n";
      }
    md << "\n" << n_dropped << " point(s) dropped.\n\n";
  }
} // namespace torshear::gap::internal
