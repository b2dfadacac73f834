#include "coupling/gap_report.h"

#include "coupling/profile_metrics.h"
#include "coupling/report_format.h"
#include "dem/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace torshear::coupling
{
  namespace
  {
    namespace fs = std::filesystem;

    std::string f(const double v, const int p = 3) { return format_number(v, p); }

    // "1 DEM run", "3 DEM runs"
    std::string runs(const unsigned int n)
    {
      return std::to_string(n) + (n == 1 ? " DEM run" : " DEM runs");
    }

    std::string settings_text(const EffectSettings &s)
    {
      if (s.empty())
        return "none";
      std::string t;
      for (const auto &[k, v] : s)
        t += (t.empty() ? "" : ", ") + k + " = " + f(v, 4);
      return t;
    }

    double normalised_rms(const Gap &g)
    {
      return g.n > 0 ? std::sqrt(g.chi2 / g.n) : NAN;
    }

    std::string yes(const bool b) { return b ? "yes" : "no"; }

    // what the fitting amplitudes can tell apart, before noise, beside what
    // the twins found under noise
    void write_identifiability(const GapResults &R, const std::string &out,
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
      const bool by_level = R.parameters.twin_fit_noise == "by level";
      md << "### What the data can tell apart (noise-free)\n\nFor each "
            "twin case, on the fitting amplitudes and in the diagnosis's own "
            "units: the baseline against the noise-free truth (its chi2 is the "
            "noncentrality; P(detect) is the chance that the noisy baseline's "
            "chi2 exceeds the 95 % threshold) and every other candidate fitted "
            "alone to that truth (delta: its "
         << (by_level ? "score, -2 ln L (chi2 + sum of ln sigma^2, each fit "
                        "divided by its own floor: the drawn noise for "
                        "measurement-level fits, exact on the truth's "
                        "baseline run, the twins' floor for DEM-level ones)," :
                        "chi2")
         << " above the planted effect's own fit; the planted fit wins a pair "
            "with probability Phi(mean / SD) of the score difference under the "
            "drawn noise, summed residual by residual; s is the RMS over the "
            "fitting residuals of the drawn noise's SD over the twins' "
            "floor: "
         << (R.parameters.twin_drawn_noise == "lab spread" ?
               "the noise is drawn at the lab's spread, below the floor, and "
               "the baseline's gap, its chi2 and P(detect) are scored against "
               "it (the baseline is a computed run of the truth's packing)" :
               "the noise is drawn at the floor, s = 1")
         << "). A rival "
            "within a few units of delta is one these data cannot tell "
            "from the planted effect: no ranking can, whatever the draws.\n\n"
            "| planted | value | chi2 baseline (n, threshold) | P(detect) | "
            "its fit's gain (P > 3.84) | nearest rival (fitted) | delta | "
            "P(planted beats it) | predicted first | found first under noise "
            "|\n|---|---|---|---|---|---|---|---|---|---|\n";
      for (const auto &id : R.identifiability)
        {
          unsigned int k = 0, n = 0;
          for (const auto &o : R.twins)
            if (o.planted == id.planted)
              {
                ++n;
                k += o.found == o.planted;
              }
          const RivalFit r = id.nearest();
          const double predicted = n * id.p_detect * id.p_fit * r.p_beaten;
          md << "| " << id.planted << " | "
             << (id.planted == "none" ? std::string("-") : f(id.value, 4)) << " | "
             << f(id.chi2_baseline, 3) << " (" << id.n << ", " << f(id.threshold, 3)
             << ") | " << f(id.p_detect, 2) << " | "
             << (r.effect.empty() ? std::string("-") :
                                    f(id.fit_gain, 3) + " (" + f(id.p_fit, 2) + ")")
             << " | "
             << (r.effect.empty() ? std::string("-") : r.effect + " " + f(r.value, 3))
             << " | " << (r.effect.empty() ? std::string("-") : f(r.delta, 3))
             << " | " << (r.effect.empty() ? std::string("-") : f(r.p_beaten, 2))
             << " | "
             << (r.effect.empty() ?
                   std::string("-") :
                   (predicted < 0.005 ? std::string("0") : f(predicted, 2)) +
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
      md << "\n(Predicted first: draws x P(detect) x P(fit's gain > 3.84) x "
            "P(planted beats the nearest rival), the three taken as "
            "independent. For \"none\", P(detect) is the false-alarm rate. "
            "`identifiability.csv` has every rival.)\n\n";
    }

    // the quality gate: every run's worst amplitude, and what was dropped
    void write_quality(const GapResults &R, const std::string &out,
                       std::ostringstream &md)
    {
      if (R.quality.empty())
        return;
      std::ofstream csv(out + "/quality.csv");
      csv << "# torque unsteadiness per amplitude of every run: RMS off a "
             "steady periodic loop over the fundamental's amplitude [-]; "
             "dropped = left out of the response library\nrun,"
             "amplitude_percent,unsteadiness,dropped\n";
      std::vector<std::string> runs;
      for (const auto &q : R.quality)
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
         << f(R.parameters.unsteadiness_limit, 3)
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
          for (const auto &q : R.quality)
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
                               f(q.amplitude_percent, 2);
                    ++n_dropped;
                  }
              }
          md << "| " << run << " | " << f(at, 2) << " | " << f(worst, 3)
             << " | " << (dropped.empty() ? "-" : "**" + dropped + "**")
             << " |\n";
        }
      md << "\n" << n_dropped << " point(s) dropped.\n\n";
    }

    void write_curve(std::ofstream &o, const std::string &label,
                     const std::string &kind, const std::vector<double> &g,
                     const std::vector<double> &m, const std::vector<double> &d)
    {
      for (std::size_t i = 0; i < g.size(); ++i)
        o << '"' << label << "\"," << kind << ',' << g[i] << ',' << m[i] << ','
          << d[i] << '\n';
    }

    // the where-table of one gap: rows per quantity and band
    void where_rows(std::ostringstream &md, std::ofstream &csv,
                    const std::string &target, const Gap &g)
    {
      for (const auto &t : g.terms)
        {
          if (t.n == 0)
            continue;
          const bool sig = t.chi2 > chi2_quantile_95(t.n);
          const std::string mean =
            t.quantity != "D" ? f(100.0 * (std::exp(t.mean_residual) - 1.0), 3) + " %" :
                                f(t.mean_residual, 3) + " pp";
          md << "| " << target << " | " << t.quantity << " | " << t.band << " | "
             << t.n << " | " << mean << " | " << f(std::sqrt(t.chi2 / t.n), 3)
             << " | " << yes(sig) << " |\n";
          csv << '"' << target << "\"," << t.quantity << ',' << t.band << ','
              << t.n << ',' << t.mean_residual << ',' << t.chi2 << ','
              << std::sqrt(t.chi2 / t.n) << ',' << sig << '\n';
        }
    }
  } // namespace

  std::string write_gap_report(const GapResults &R,
                               const std::string &script_directory)
  {
    const std::string out = R.parameters.output_directory;
    fs::create_directories(out);
    const auto &bands = R.bands;
    std::ostringstream md;
    md << "# Sim-to-real gap diagnosis\n\n"
       << "Models: the **full** specimen (" << R.n_soil_full
       << " soil spheres) is the baseline of the lab comparison; the "
          "**screening** model (" << R.n_soil_screening
       << " soil spheres, same material, law, confinement and loading rule) "
          "measured every candidate's response. On the full model the "
          "measurement effects are exact (its own recorded series through the "
          "measurement chain) and the DEM-level effects are the screening "
          "model's changes carried over amplitude by amplitude; the "
          "attributed effects are then run on the full specimen "
          "(\"confirmed\"). Every number below names its model. Method and "
          "equations: docs/theory/gap_diagnosis.md.\n\n"
       << "Cost: " << runs(R.runs_side_by_side) << " side by side in child "
          "processes ("
       << f(R.seconds_side_by_side, 4) << " s wall-clock), then "
       << runs(R.runs_screening) << " of the screening model ("
       << f(R.seconds_screening, 4) << " s) and " << runs(R.runs_full)
       << " of the full specimen (" << f(R.seconds_full, 4) << " s) in this "
          "process; "
       << f(R.seconds_total, 4) << " s in all in this invocation (runs "
          "finished before are reused).\n\n";

    // baselines side by side
    md << "## Baselines\n\n| amplitude | screening gamma [%] | G [MPa] | D [%] | "
          "full gamma [%] | G [MPa] | D [%] |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < R.full_baseline.modulus.size(); ++i)
      md << "| " << i + 1 << " | " << f(R.screening_baseline.gamma_percent[i])
         << " | " << f(1e-6 * R.screening_baseline.modulus[i], 4) << " | "
         << f(R.screening_baseline.damping_percent[i]) << " | "
         << f(R.full_baseline.gamma_percent[i]) << " | "
         << f(1e-6 * R.full_baseline.modulus[i], 4) << " | "
         << f(R.full_baseline.damping_percent[i]) << " |\n";
    {
      // screening against full on the baseline, in units of the noise floor
      TargetCurve t;
      t.gamma_percent = R.full_baseline.gamma_percent;
      t.modulus = R.full_baseline.modulus;
      t.damping_percent = R.full_baseline.damping_percent;
      const Gap g = gap_between(R.screening_baseline, t, R.noise, bands);
      md << "\nScreening against full (noise floor of the real data): "
            "normalised RMS " << f(normalised_rms(g)) << " over " << g.n
         << " residuals, " << (g.significant() ? "**outside**" : "inside")
         << " the noise floor. Per term: ";
      for (const auto &t2 : g.terms)
        if (t2.n > 0)
          md << t2.quantity << " " << t2.band << " "
             << (t2.quantity != "D" ?
                   f(100 * (std::exp(t2.mean_residual) - 1), 3) + " %" :
                   f(t2.mean_residual, 3) + " pp")
             << "; ";
      md << "\nThe screening model measures changes, not levels: its "
            "responses are applied to the full baseline as factors on G and "
            "differences in D.\n\n";
    }

    // noise floor
    {
      std::ofstream csv(out + "/noise_floor.csv");
      csv << "# SDs of ln G0, ln(G/G0) per band [-] and D per band "
             "[percentage points]: lab (frequencies and replicates), DEM "
             "(real: cycle to cycle in the full baseline run, and packings; "
             "twin: "
          << (R.twin_floor_from_emulation ?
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
      for (const auto &t : R.parameters.noise_tests)
        md << t << " ";
      md << "(spread between frequencies and replicates). DEM: cycle-to-cycle "
            "spread of the baseline run (within-specimen repeatability)"
         << (R.seed_curves.size() > 1 ?
               " and " + std::to_string(R.seed_curves.size()) + " screening packings" :
               std::string(" (one packing: seed-to-seed spread not measured)"))
         << ". Real data use the full model's floor"
         << (R.fit_by_level ?
               " ('real'; an emulated DEM-level fit divides by it with the "
               "screening library's emulation error added, 'real emulated')" :
               "")
         << ". The twins' DEM part is "
         << (R.twin_floor_from_emulation ?
               "the screening library's leave-one-out emulation error over " +
                 std::to_string(R.emulation.left_out.size()) +
                 " of its DEM runs (each emulated from the others, over twice "
                 "the library's spacing): what parts a twin's truth run from "
                 "its emulation; every twin run shares the one packing" :
               std::string("the screening model's cycle-to-cycle spread and "
                           "packings"))
         << ". The noise drawn on the twins' truths ('twin drawn') is "
         << (R.parameters.twin_drawn_noise == "lab spread" ?
               "the lab's spread alone: a truth is a separate run and already "
               "differs from its emulation by the model's error, which the "
               "twins' fits divide by; the baseline's gap, a computed run of "
               "the truth's packing, is tested against the drawn noise" :
               "the twins' whole floor")
         << ". SDs of ln G0 and of ln(G/G0) (about relative SDs) and of "
            "D in percentage points.\n\n| floor | quantity | band | lab | DEM | "
            "used |\n|---|---|---|---|---|---|\n";
      std::vector<std::pair<std::string, const GapNoise *>> floors{
        {"real", &R.noise},
        {"real emulated", &R.noise_emulated},
        {"twin", &R.twin_noise},
        {"twin drawn", &R.twin_drawn}};
      // the twins' floors at their other confinements (their own
      // emulation error, 'twin confinement floor = own')
      for (std::size_t k = 0; k < R.twin_condition_noise.size(); ++k)
        floors.push_back({"twin " + R.twin_conditions[k].model.substr(
                                      R.twin_conditions[k].model.find(' ') + 1),
                          &R.twin_condition_noise[k]});
      for (const auto &[name, n] : floors)
        {
          if (name == "real emulated" && !R.fit_by_level)
            continue;
          md << "| " << name << " | ln G0 | - | " << f(n->lab_log_g0) << " | "
             << f(n->dem_log_g0) << " | " << f(n->sd_log_g0) << " |\n";
          csv << name << ",lnG0,-," << n->lab_log_g0 << ',' << n->dem_log_g0
              << ',' << n->sd_log_g0 << '\n';
          for (unsigned int b = 0; b < bands.n_bands(); ++b)
            {
              md << "| " << name << " | ln(G/G0) | " << bands.names[b] << " | "
                 << f(n->lab_shape[b]) << " | " << f(n->dem_shape[b]) << " | "
                 << f(n->sd_shape[b]) << " |\n| " << name << " | D [pp] | "
                 << bands.names[b] << " | " << f(n->lab_damping[b]) << " | "
                 << f(n->dem_damping[b]) << " | " << f(n->sd_damping[b]) << " |\n";
              csv << name << ",ln(G/G0)," << bands.names[b] << ','
                  << n->lab_shape[b] << ',' << n->dem_shape[b] << ','
                  << n->sd_shape[b] << '\n'
                  << name << ",D," << bands.names[b] << ',' << n->lab_damping[b]
                  << ',' << n->dem_damping[b] << ',' << n->sd_damping[b] << '\n';
            }
        }
      md << "\n";
    }

    // where
    {
      std::ofstream csv(out + "/where.csv");
      csv << "# full baseline against each lab test: mean residual (model - "
             "lab; ln G or percentage points), chi2, normalised RMS, "
             "significant at 95 %\ntarget,quantity,band,n,mean_residual,chi2,"
             "normalised_rms,significant\n";
      md << "## 1. Where the gap lies (full baseline)\n\nResiduals model - "
            "lab at the lab's strains, normalised by the noise floor of the "
            "band; significant when chi2 exceeds its 95 % quantile.\n\n"
            "| test | quantity | band | n | mean (model - lab) | normalised "
            "RMS | significant |\n|---|---|---|---|---|---|---|\n";
      for (const auto &t : R.fit_targets)
        where_rows(md, csv, t.label + " (fit)",
                   gap_between(R.full_baseline, t, R.noise, bands));
      for (const auto &h : R.heldout)
        if (h.evaluated)
          where_rows(md, csv, h.test + " (held out)", h.before);
      md << "\nGap on the fit tests: chi2 = " << f(R.diagnosis.before.chi2, 4)
         << " on " << R.diagnosis.before.n << " residuals (95 % quantile "
         << f(chi2_quantile_95(R.diagnosis.before.n), 4) << "): "
         << (R.diagnosis.before.significant() ? "**significant**" : "not significant")
         << ".\nLoop shape is not compared: the lab table holds G and D, not "
            "loops.\n\n";
      // along the height: the full run's strain profile against the
      // continuum reference (no lab data there: DEM against continuum)
      const std::string prof = R.full_twist_directory + "/profiles.csv";
      if (fs::exists(prof))
        {
          const auto c = read_columns(
            prof, {"amplitude", "r2", "band_over_H", "torque_ratio", "rms_gamma"});
          md << "Along the height (full baseline, " << prof
             << "): the DEM strain profile against the continuum reference "
                "of the same specimen (no lab profile exists).\n\n| amplitude "
                "[%] | R^2 of the twist line | twist band / H | T(0.8R)/T(R) | "
                "RMS of gamma/gamma_nominal, DEM - continuum |\n"
                "|---|---|---|---|---|\n";
          for (std::size_t i = 0; i < c[0].size(); ++i)
            md << "| " << f(c[0][i]) << " | " << f(c[1][i]) << " | "
               << f(c[2][i]) << " | " << f(c[3][i]) << " | " << f(c[4][i])
               << " |\n";
          md << "\n";
        }
      else
        md << "Along the height: no profiles.csv in the full baseline's "
              "output (" << prof << ").\n\n";
    }

    // which
    {
      std::ofstream csv(out + "/ranking.csv");
      csv << "# each candidate fitted alone on the fit tests (full model); "
             "explained = 1 - chi2_after/chi2_before per band"
          << (R.fit_by_level ?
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
         << (R.fit_by_level ?
               "-2 ln L after the fit (chi2 + sum of ln sigma^2 on the points "
               "every fit covers: a fit with a DEM-level effect, emulated from "
               "the screening runs, divides by the floor with the library's "
               "emulation error added, 'real emulated' in the noise floor "
               "table; a measurement-level one by the floor)" :
               "chi2 after the fit")
         << "; 95 % range where chi2 <= min + 3.84; significant when "
         << (R.fit_by_level ?
               "its -2 ln L is more than 3.84 below the baseline's (the "
               "likelihood ratio; the baseline, a computed run, against the "
               "floor)" :
               "it lowers chi2 by more than 3.84")
         << " (each against its own floor).\n\n| rank | effect | fitted "
            "value | 95 % range | chi2 before | after | significant |";
      for (const auto &b : bands.names)
        md << " explained " << b << " |";
      md << "\n|---|---|---|---|---|---|---|";
      for (std::size_t b = 0; b < bands.names.size(); ++b)
        md << "---|";
      md << "\n";
      unsigned int rank = 1;
      for (const auto &e : R.diagnosis.ranking)
        {
          md << "| " << rank << " | " << e.effect << " | " << f(e.value, 4)
             << " | " << f(e.low, 3) << " - " << f(e.high, 3) << " | "
             << f(e.before.chi2, 4) << " | " << f(e.after.chi2, 4) << " | "
             << yes(e.significant) << " |";
          csv << rank << ",\"" << e.effect << "\"," << e.value << ',' << e.low
              << ',' << e.high << ',' << e.before.chi2 << ',' << e.after.chi2
              << ',' << e.delta_chi2 << ',' << e.significant;
          for (const auto &b : bands.names)
            {
              md << " " << f(100 * e.explained(b), 3) << " % |";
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
      for (const auto &e : R.diagnosis.greedy)
        {
          md << step << ". " << e.effect << " = " << f(e.value, 4) << " ("
             << f(e.low, 3) << " - " << f(e.high, 3) << "): chi2 "
             << f(e.before.chi2, 4) << " -> " << f(e.after.chi2, 4)
             << (e.after.significant() ? " (still significant)" :
                                         " (inside the noise)")
             << "\n";
          g << step++ << ",\"" << e.effect << "\"," << e.value << ',' << e.low
            << ',' << e.high << ',' << e.before.chi2 << ',' << e.after.chi2
            << ',' << e.after.significant() << '\n';
        }
      if (R.diagnosis.greedy.empty())
        md << "none accepted (no significant gap, or no candidate lowers it "
              "significantly).\n";
      md << "\nAttributed: " << settings_text(R.diagnosis.attributed) << ".\n\n";
    }

    // how far
    {
      std::ofstream csv(out + "/heldout.csv");
      csv << "# chi2 of the full baseline, of the full model with the "
             "attributed effects (emulated) and of the confirmed full run\n"
             "test,model,n,chi2_before,chi2_after,chi2_confirmed,"
             "significant_before,significant_after\n";
      md << "## 3. How far it shrinks\n\nNormalised RMS (1 = at the noise "
            "floor) before and after the attributed effects; \"confirmed\": "
            "the full specimen run with "
         << settings_text(R.confirmed_settings) << ".\n\n| test | role | model "
            "| n | before | after (emulated) | confirmed |\n|---|---|---|---|---|---|---|\n";
      for (const auto &t : R.fit_targets)
        {
          const Gap b = gap_between(R.full_baseline, t, R.noise, bands);
          const Gap a = gap_between(emulate(R.full, R.diagnosis.attributed), t,
                                    R.noise, bands);
          md << "| " << t.label << " | fit | full | " << b.n << " | "
             << f(normalised_rms(b)) << " | " << f(normalised_rms(a)) << " | "
             << (R.has_confirmed ?
                   f(normalised_rms(gap_between(R.confirmed_curve, t, R.noise, bands))) :
                   std::string("-"))
             << " |\n";
          csv << '"' << t.label << "\",full," << b.n << ',' << b.chi2 << ','
              << a.chi2 << ','
              << (R.has_confirmed ?
                    gap_between(R.confirmed_curve, t, R.noise, bands).chi2 : NAN)
              << ',' << b.significant() << ',' << a.significant() << '\n';
        }
      for (const auto &h : R.heldout)
        {
          if (!h.evaluated)
            {
              md << "| " << h.test << " | held out | - | - | not evaluated: "
                 << h.note << " | | |\n";
              csv << '"' << h.test << "\",none,0,,,,,\n";
              continue;
            }
          md << "| " << h.test << " | held out | " << h.model << " | "
             << h.before.n << " | " << f(normalised_rms(h.before)) << " | "
             << f(normalised_rms(h.after)) << " | "
             << (h.has_confirmed ? f(normalised_rms(h.confirmed)) : std::string("-"))
             << " |\n";
          csv << '"' << h.test << "\",\"" << h.model << "\"," << h.before.n
              << ',' << h.before.chi2 << ',' << h.after.chi2 << ','
              << (h.has_confirmed ? h.confirmed.chi2 : NAN) << ','
              << h.before.significant() << ',' << h.after.significant() << '\n';
        }
      md << "\n";
    }

    // responses
    {
      std::ofstream csv(out + "/responses.csv");
      csv << "# every computed value of every candidate: G [Pa], D [%] per "
             "amplitude, screening model and full model; G_scatter [Pa] and "
             "D_scatter [%]: the run's |cycle 1 - mean of the cycles| (empty: "
             "not a run)\nmodel,effect,value,"
             "amplitude_index,gamma_percent,G,D,G_scatter,D_scatter\n";
      for (const ResponseLibrary *lib : {&R.screening, &R.full})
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
      md << "## Candidates\n\n| effect | parameter | level | baseline | range "
            "| computed values | signature | full model |\n|---|---|---|---|---|---|---|---|\n";
      for (const auto &e : R.catalogue)
        {
          const auto &r = R.screening.effect(e.name);
          md << "| " << e.name << " | " << e.parameter << " | "
             << (e.level == EffectLevel::dem ? "DEM run" : "measurement chain")
             << " | " << f(e.baseline, 4) << " | " << f(e.low, 3) << " - "
             << f(e.high, 3) << " | " << r.values.size() << " | " << e.signature
             << " | " << R.full_source.at(e.name) << " |\n";
        }
      md << "\n";
    }

    write_quality(R, out, md);

    // twins
    if (!R.twins.empty())
      {
        std::ofstream csv(out + "/twins.csv");
        csv << "# planted value (not told to the diagnosis) and its answer; "
               "held-out chi2 against the noise-free truth\nplanted,"
               "planted_value,noise_seed,found,found_value,low95,high95,"
               "detectable,heldout_chi2_before,heldout_chi2_after,recovered\n";
        md << "## 4. Proof on withheld effects (twin experiments, screening "
              "model)\n\nTruth: the screening model with one effect at "
           << f(R.parameters.twin_planted_fraction, 3)
           << (R.parameters.twin_planted_from == "baseline"
                 ? " of the way from its baseline to the farther end of its "
                   "range"
                 : " of its range from the low end")
           << " (off the computed grid; DEM-level effects are a "
              "real run at that value), noise drawn at "
           << (R.parameters.twin_drawn_noise == "lab spread" ?
                 "the lab's spread (the baseline's gap is tested against it, "
                 "the fits divide by the twins' floor" :
                 "the twins' floor (the fits divide by it too")
           << (R.parameters.twin_fit_noise == "by level" ?
                 "; a fit by measurement-level effects alone, exact on the "
                 "truth's own baseline run, divides by the drawn noise, "
                 "the fits are ranked by -2 ln L, and a fit is significant "
                 "by its likelihood ratio against the baseline, exact) " :
                 "; the fits are ranked by chi2) ")
           << R.parameters.twin_noise_draws << " times per case (seed "
           << R.parameters.twin_noise_seed << " + 1000 draw + case); the diagnosis "
              "fits on the amplitudes not held out (held out: ";
        for (const double a : R.parameters.twin_heldout_amplitudes)
          md << a << " % ";
        md << ") with every candidate, and the recovered fraction of the "
              "planted gap is 1 - sqrt(chi2 after / chi2 before) on the "
              "held-out amplitudes against the noise-free truth.";
        if (!R.twin_conditions.empty())
          {
            md << " Fitting data at the screening case's own confinement "
                  "and at";
            for (const auto &L : R.twin_conditions)
              md << " " << L.model.substr(L.model.find(' ') + 1);
            md << " ('twin confinements': the screening specimen built and "
                  "confined there, every candidate and every truth run there, "
                  "each confinement's truth with its own noise draw, one value "
                  "per effect fitted on all of them; compliance keeps the "
                  "spring of the first confinement; the lab spread is the "
                  "first confinement's at every one, and an emulated fit "
                  "divides by "
               << (R.parameters.twin_confinement_floor == "own" &&
                       R.twin_floor_from_emulation ?
                     "each confinement's own emulation error (its 'twin "
                     "<p>kPa' floor in the noise-floor table)" :
                     "the first confinement's emulation error at every one")
               << ").";
          }
        md << "\n\n"
              "| planted | value | noise seed | found | fitted | 95 % range | planted gap "
              "significant | recovered (held out) |\n|---|---|---|---|---|---|---|---|\n";
        for (const auto &o : R.twins)
          {
            md << "| " << o.planted << " | "
               << (o.planted == "none" ? std::string("-") : f(o.planted_value, 4))
               << " | " << o.noise_seed << " | " << o.found << " | "
               << (o.found == "none" ? std::string("-") : f(o.found_value, 4))
               << " | "
               << (o.found == "none" ? std::string("-") :
                                       f(o.low, 3) + " - " + f(o.high, 3))
               << " | " << yes(o.detectable) << " | "
               << (o.planted == "none" ? std::string("-") :
                                         f(100 * o.recovered, 3) + " %")
               << " |\n";
            csv << '"' << o.planted << "\"," << o.planted_value << ','
                << o.noise_seed << ",\"" << o.found << "\"," << o.found_value << ',' << o.low << ','
                << o.high << ',' << o.detectable << ',' << o.heldout_before
                << ',' << o.heldout_after << ',' << o.recovered << '\n';
          }
        const auto &m = R.confusion;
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
        unsigned int n_rec = 0, n_det = 0;
        for (const auto &o : R.twins)
          if (o.planted != "none" && o.found == o.planted)
            {
              ++n_det;
              n_rec += o.recovered >= 0.7;
            }
        md << "\nPlanted effect ranked first in " << m.n_correct << " of "
           << m.n_twins << " twins (" << f(100.0 * m.n_correct / std::max(1u, m.n_twins), 3)
           << " %, target >= 80 %); null twin: no significant gap in "
           << m.n_null - m.n_null_gap << " of " << m.n_null << " draws"
           << (m.null_clean ? "" : " (a false alarm of the 95 % threshold "
                                   "is expected in 5 % of the draws)")
           << "; recovered >= 70 % on held-out amplitudes in " << n_rec << " of "
           << n_det << " correctly named twins. `twins.csv` keeps every planted "
              "value and answer.\n\n";
        write_identifiability(R, out, md);
      }

    // curves for the figures
    {
      std::ofstream csv(out + "/curves.csv");
      csv << "label,kind,gamma_percent,G,D\n";
      for (const auto &t : R.fit_targets)
        write_curve(csv, t.label, "lab_fit", t.gamma_percent, t.modulus,
                    t.damping_percent);
      for (const auto &t : R.heldout_targets)
        write_curve(csv, t.label, "lab_heldout", t.gamma_percent, t.modulus,
                    t.damping_percent);
      const auto &b = R.full_baseline;
      write_curve(csv, "full baseline", "model", b.gamma_percent, b.modulus,
                  b.damping_percent);
      const auto a = emulate(R.full, R.diagnosis.attributed);
      write_curve(csv, "full + " + settings_text(R.diagnosis.attributed) + " (emulated)",
                  "model", a.gamma_percent, a.modulus, a.damping_percent);
      if (R.has_confirmed)
        write_curve(csv, "full + " + settings_text(R.confirmed_settings) + " (run)",
                    "model", R.confirmed_curve.gamma_percent,
                    R.confirmed_curve.modulus, R.confirmed_curve.damping_percent);
    }
    md << "Figures: `gap_curves.png` (G and D: lab, baseline, attributed), "
          "`responses.png` (each candidate's change of the screening model), "
          "`confusion.png`.\n";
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
} // namespace torshear::coupling
