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
    // one row per floor, quantity and band (Markdown and noise_floor.csv)
    void noise_floor_rows(const GapResults &results, std::ostringstream &md,
                          std::ofstream &csv)
    {
      const auto &bands = results.bands;
      std::vector<std::pair<std::string, const GapNoise *>> floors{
        {"real", &results.noise},
        {"real emulated", &results.noise_emulated},
        {"twin", &results.twin_noise},
        {"twin drawn", &results.twin_drawn}};
      // the twins' floors at their other confinements (their own
      // emulation error, 'twin confinement floor = own')
      for (std::size_t k = 0; k < results.twin_condition_noise.size(); ++k)
        floors.push_back(
          {"twin " + results.twin_conditions[k].model.substr(
                       results.twin_conditions[k].model.find(' ') + 1),
           &results.twin_condition_noise[k]});
      for (const auto &[name, n] : floors)
        {
          if (name == "real emulated" && !results.fit_by_level)
            continue;
          md << "| " << name << " | ln G0 | - | " << format_value(n->lab_log_g0)
             << " | " << format_value(n->dem_log_g0) << " | "
             << format_value(n->sd_log_g0) << " |\n";
          csv << name << ",lnG0,-," << n->lab_log_g0 << ',' << n->dem_log_g0
              << ',' << n->sd_log_g0 << '\n';
          for (unsigned int b = 0; b < bands.n_bands(); ++b)
            {
              md << "| " << name << " | ln(G/G0) | " << bands.names[b] << " | "
                 << format_value(n->lab_shape[b]) << " | "
                 << format_value(n->dem_shape[b]) << " | "
                 << format_value(n->sd_shape[b]) << " |\n| " << name
                 << " | D [pp] | " << bands.names[b] << " | "
                 << format_value(n->lab_damping[b]) << " | "
                 << format_value(n->dem_damping[b]) << " | "
                 << format_value(n->sd_damping[b]) << " |\n";
              csv << name << ",ln(G/G0)," << bands.names[b] << ','
                  << n->lab_shape[b] << ',' << n->dem_shape[b] << ','
                  << n->sd_shape[b] << '\n'
                  << name << ",D," << bands.names[b] << ',' << n->lab_damping[b]
                  << ',' << n->dem_damping[b] << ',' << n->sd_damping[b]
                  << '\n';
            }
        }
    }
  } // namespace

  // The noise floors (noise_floor.csv).
  void write_noise_floor(const GapResults &results, const std::string &out,
                         std::ostringstream &md)
  {
    std::ofstream csv(out + "/noise_floor.csv");
    csv
      << "# SDs of ln G0, ln(G/G0) per band [-] and D per band "
         "[percentage points]: lab (frequencies and replicates), DEM "
         "(real: cycle to cycle in the full baseline run, and packings; "
         "twin: "
      << (results.twin_floor_from_emulation ?
            "the screening library's leave-one-out emulation error" :
            "cycle to cycle in the screening baseline run, and packings")
      << "), used (quadrature, floored at 0.01 and 0.1 pp); floor 'real' "
         "with the full model, 'real emulated' the same with the "
         "screening library's emulation error in the DEM part (what an "
         "emulated fit on the real data divides by, 'fit noise = by "
         "level'), 'twin' with the screening model (the twins' DEM-level fits "
         "divide by it), 'twin drawn' the noise drawn on the twins' "
         "truths and the floor of their baselines' gaps\nfloor,"
         "quantity,band,lab,dem,used\n";
    md << "## Noise floor\n\nLab tests: ";
    for (const auto &t : results.parameters.noise_tests)
      md << t << " ";
    md << "(frequencies and replicates). DEM: the baseline's cycle-to-cycle "
          "spread"
       << (results.seed_curves.size() > 1 ?
             " and " + std::to_string(results.seed_curves.size()) +
               " screening packings" :
             std::string(" (one packing: seed-to-seed spread not measured)"))
       << ". Twins' DEM part: "
       << (results.twin_floor_from_emulation ?
             "the screening library's leave-one-out emulation error over " +
               std::to_string(results.emulation.left_out.size()) +
               " of its DEM runs" :
             std::string("the screening model's cycle-to-cycle spread and "
                         "packings"))
       << "; noise drawn on the twins' truths: "
       << (results.parameters.twin_drawn_noise == TwinDrawnNoise::lab_spread ?
             "the lab's spread alone" :
             "the twins' whole floor")
       << " " << how_to_read("noise-floor")
       << ".\n\n"
          "| floor | quantity | band | lab | DEM | "
          "used |\n|---|---|---|---|---|---|\n";
    noise_floor_rows(results, md, csv);
    md << "\n";
  }

  // 1. Where the gap lies (where.csv), and along the height.
  void write_where(const GapResults &results, const std::string &out,
                   std::ostringstream &md)
  {
    const auto &bands = results.bands;
    std::ofstream csv(out + "/where.csv");
    csv << "# full baseline against each lab test: mean residual (model - "
           "lab; ln G or percentage points), chi2, normalised RMS, "
           "significant at 95 %\ntarget,quantity,band,n,mean_residual,chi2,"
           "normalised_rms,significant\n";
    md << "## 1. Where the gap lies (full baseline)\n\nResiduals model - "
          "lab, normalised by the band's noise floor "
       << how_to_read("where-the-gap-lies")
       << ".\n\n"
          "| test | quantity | band | n | mean (model - lab) | normalised "
          "RMS | significant |\n|---|---|---|---|---|---|---|\n";
    for (const auto &t : results.fit_targets)
      where_rows(md, csv, t.label + " (fit)",
                 gap_between(results.full_baseline, t, results.noise, bands));
    for (const auto &h : results.heldout)
      if (h.evaluated)
        where_rows(md, csv, h.test + " (held out)", h.before);
    md << "\nGap on the fit tests: chi2 = "
       << format_value(results.diagnosis.before.chi2, 4) << " on "
       << results.diagnosis.before.n << " residuals (95 % quantile "
       << format_value(chi2_quantile_95(results.diagnosis.before.n), 4) << "): "
       << (results.diagnosis.before.significant() ? "**significant**" :
                                                    "not significant")
       << ".\n\n";
    // along the height: the full run's strain profile against the
    // continuum reference (no lab data there: DEM against continuum)
    const std::string prof = results.full_twist_directory + "/profiles.csv";
    if (fs::exists(prof))
      {
        const auto c =
          coupling::read_columns(prof, {"amplitude", "r2", "band_over_H",
                                        "torque_ratio", "rms_gamma"});
        md << "Along the height (full baseline, " << prof
           << "): DEM against the continuum reference.\n\n| amplitude "
              "[%] | R^2 of the twist line | twist band / H | T(0.8R)/T(R) | "
              "RMS of gamma/gamma_nominal, DEM - continuum |\n"
              "|---|---|---|---|---|\n";
        for (std::size_t i = 0; i < c[0].size(); ++i)
          md << "| " << format_value(c[0][i]) << " | " << format_value(c[1][i])
             << " | " << format_value(c[2][i]) << " | " << format_value(c[3][i])
             << " | " << format_value(c[4][i]) << " |\n";
        md << "\n";
      }
    else
      md << "Along the height: no profiles.csv in the full baseline's "
            "output ("
         << prof << ").\n\n";
  }

  // 2. Which effect explains it (ranking.csv, greedy.csv).
  void write_which(const GapResults &results, const std::string &out,
                   std::ostringstream &md)
  {
    const auto &bands = results.bands;
    std::ofstream csv(out + "/ranking.csv");
    csv << "# each candidate fitted alone on the fit tests (full model); "
           "explained = 1 - chi2_after/chi2_before per band"
        << (results.fit_by_level ?
              "; delta_chi2: the likelihood ratio, -2 ln L of the baseline "
              "(exact, the floor) minus the fit's (its own floor)" :
              "")
        << "\nrank,effect,"
           "value,low95,high95,chi2_before,chi2_after,delta_chi2,"
           "significant";
    for (const auto &b : bands.names)
      csv << ",explained_" << b;
    csv << '\n';
    md << "## 2. Which effect explains it (fit tests, full model)\n\n"
          "Each candidate fitted alone over its range; ranked by "
       << (results.fit_by_level ? "-2 ln L after the fit" :
                                  "chi2 after the fit")
       << "; 95 % range where chi2 <= min + 3.84; significant by "
       << (results.fit_by_level ? "the likelihood ratio" :
                                  "a drop of chi2 over 3.84")
       << " " << how_to_read("which-effect-explains-it")
       << ".\n\n| rank | effect | fitted "
          "value | 95 % range | chi2 before | after | significant |";
    for (const auto &b : bands.names)
      md << " explained " << b << " |";
    md << "\n|---|---|---|---|---|---|---|";
    for (std::size_t b = 0; b < bands.names.size(); ++b)
      md << "---|";
    md << "\n";
    unsigned int rank = 1;
    for (const auto &e : results.diagnosis.ranking)
      {
        md << "| " << rank << " | " << e.effect << " | "
           << format_value(e.value, 4) << " | " << format_value(e.low, 3)
           << " - " << format_value(e.high, 3) << " | "
           << format_value(e.before.chi2, 4) << " | "
           << format_value(e.after.chi2, 4) << " | " << yes(e.significant)
           << " |";
        csv << rank << ",\"" << e.effect << "\"," << e.value << ',' << e.low
            << ',' << e.high << ',' << e.before.chi2 << ',' << e.after.chi2
            << ',' << e.delta_chi2 << ',' << e.significant;
        for (const auto &b : bands.names)
          {
            md << " " << format_value(100 * e.explained(b), 3) << " % |";
            csv << ',' << e.explained(b);
          }
        md << "\n";
        csv << '\n';
        ++rank;
      }
    md << "\nGreedy combination (the best significant effect kept, the "
          "rest fitted again on top):\n\n";
    std::ofstream g(out + "/greedy.csv");
    g << "step,effect,value,low95,high95,chi2_before,chi2_after,significant_after\n";
    unsigned int step = 1;
    for (const auto &e : results.diagnosis.greedy)
      {
        md << step << ". " << e.effect << " = " << format_value(e.value, 4)
           << " (" << format_value(e.low, 3) << " - " << format_value(e.high, 3)
           << "): chi2 " << format_value(e.before.chi2, 4) << " -> "
           << format_value(e.after.chi2, 4)
           << (e.after.significant() ? " (still significant)" :
                                       " (inside the noise)")
           << "\n";
        g << step++ << ",\"" << e.effect << "\"," << e.value << ',' << e.low
          << ',' << e.high << ',' << e.before.chi2 << ',' << e.after.chi2 << ','
          << e.after.significant() << '\n';
      }
    if (results.diagnosis.greedy.empty())
      md << "none accepted (no significant gap, or no candidate lowers it "
            "significantly).\n";
    md << "\nAttributed: " << settings_text(results.diagnosis.attributed)
       << ".\n\n";
  }

  // 3. How far it shrinks (heldout.csv).
  void write_how_far(const GapResults &results, const std::string &out,
                     std::ostringstream &md)
  {
    const auto &bands = results.bands;
    std::ofstream csv(out + "/heldout.csv");
    csv << "# chi2 of the full baseline, of the full model with the "
           "attributed effects (emulated) and of the confirmed full run\n"
           "test,model,n,chi2_before,chi2_after,chi2_confirmed,"
           "significant_before,significant_after\n";
    md
      << "## 3. How far it shrinks\n\nNormalised RMS before and after the "
         "attributed effects; \"confirmed\": the full specimen run with "
      << settings_text(results.confirmed_settings) << " "
      << how_to_read("how-far-it-shrinks")
      << ".\n\n| test | role | model "
         "| n | before | after (emulated) | confirmed |\n|---|---|---|---|---|---|---|\n";
    for (const auto &t : results.fit_targets)
      {
        const Gap b =
          gap_between(results.full_baseline, t, results.noise, bands);
        const Gap a =
          gap_between(emulate(results.full, results.diagnosis.attributed), t,
                      results.noise, bands);
        md << "| " << t.label << " | fit | full | " << b.n << " | "
           << format_value(normalised_rms(b)) << " | "
           << format_value(normalised_rms(a)) << " | "
           << (results.has_confirmed ? format_value(normalised_rms(
                                         gap_between(results.confirmed_curve, t,
                                                     results.noise, bands))) :
                                       std::string("-"))
           << " |\n";
        csv << '"' << t.label << "\",full," << b.n << ',' << b.chi2 << ','
            << a.chi2 << ','
            << (results.has_confirmed ?
                  gap_between(results.confirmed_curve, t, results.noise, bands)
                    .chi2 :
                  NAN)
            << ',' << b.significant() << ',' << a.significant() << '\n';
      }
    for (const auto &h : results.heldout)
      {
        if (!h.evaluated)
          {
            md << "| " << h.test
               << " | held out | - | - | not evaluated: " << h.note
               << " | | |\n";
            csv << '"' << h.test << "\",none,0,,,,,\n";
            continue;
          }
        md << "| " << h.test << " | held out | " << h.model << " | "
           << h.before.n << " | " << format_value(normalised_rms(h.before))
           << " | " << format_value(normalised_rms(h.after)) << " | "
           << (h.has_confirmed ? format_value(normalised_rms(h.confirmed)) :
                                 std::string("-"))
           << " |\n";
        csv << '"' << h.test << "\",\"" << h.model << "\"," << h.before.n << ','
            << h.before.chi2 << ',' << h.after.chi2 << ','
            << (h.has_confirmed ? h.confirmed.chi2 : NAN) << ','
            << h.before.significant() << ',' << h.after.significant() << '\n';
      }
    md << "\n";
  }

  // The candidates and every computed response (responses.csv).
  void write_responses(const GapResults &results, const std::string &out,
                       std::ostringstream &md)
  {
    std::ofstream csv(out + "/responses.csv");
    csv << "# every computed value of every candidate: G [Pa], D [%] per "
           "amplitude, screening model and full model; G_scatter [Pa] and "
           "D_scatter [%]: the run's |cycle 1 - mean of the cycles| (empty: "
           "not a run)\nmodel,effect,value,"
           "amplitude_index,gamma_percent,G,D,G_scatter,D_scatter\n";
    for (const ResponseLibrary *lib : {&results.screening, &results.full})
      for (const auto &e : lib->effects)
        for (std::size_t k = 0; k < e.values.size(); ++k)
          for (std::size_t i = 0; i < e.curves[k].modulus.size(); ++i)
            csv << lib->model << ",\"" << e.spec.name << "\"," << e.values[k]
                << ',' << i << ',' << e.curves[k].gamma_percent[i] << ','
                << e.curves[k].modulus[i] << ','
                << e.curves[k].damping_percent[i] << ','
                << (i < e.curves[k].modulus_scatter.size() ?
                      std::to_string(e.curves[k].modulus_scatter[i]) :
                      std::string())
                << ','
                << (i < e.curves[k].damping_scatter.size() ?
                      std::to_string(e.curves[k].damping_scatter[i]) :
                      std::string())
                << '\n';
    md
      << "## Candidates\n\n| effect | parameter | level | baseline | range "
         "| computed values | signature | full model |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto &e : results.catalogue)
      {
        const auto &r = results.screening.effect(e.name);
        md << "| " << e.name << " | " << e.parameter << " | "
           << (e.level == EffectLevel::dem ? "DEM run" : "measurement chain")
           << " | " << format_value(e.baseline, 4) << " | "
           << format_value(e.low, 3) << " - " << format_value(e.high, 3)
           << " | " << r.values.size() << " | " << e.signature << " | "
           << results.full_source.at(e.name) << " |\n";
      }
    md << "\n";
  }
} // namespace torshear::gap::internal
