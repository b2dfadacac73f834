#include "coupling/torsion/torsion_results.h"

#include "common/csv_table.h"
#include "common/version.h"

#include "common/report_format.h"
#include "coupling/analysis/response_quality.h"
#include "coupling/torsion/profile_lockin.h"

#include "common/csv_writer.h"
#include "common/errors.h"
#include "coupling/analysis/hysteresis_loops.h"
#include "coupling/analysis/lab_data.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace torshear::coupling
{
  namespace
  {
    namespace fs = std::filesystem;

  } // namespace

  TwistSeries read_twist_series(const std::string &file)
  {
    if (!std::filesystem::exists(file))
      throw InputError("cannot open '" + file + "'.");
    const CsvTable table = CsvTable::read(file);
    // the interval means when the file has them (dem/specimen/torsion_test.h)
    const std::string suffix = table.has_column("time_mean") ? "_mean" : "";
    TwistSeries s;
    s.time = table.numbers("time" + suffix);
    s.gamma = table.numbers("gamma" + suffix);
    s.top = table.numbers("torque_top" + suffix);
    s.base = table.numbers("torque_base" + suffix);
    s.tau = table.numbers("tau" + suffix);
    if (table.has_column("torque_membrane"))
      {
        s.membrane = table.numbers("torque_membrane");
        if (std::all_of(s.membrane.begin(), s.membrane.end(),
                        [](const double v) { return v == 0.0; }))
          s.membrane.clear();
      }
    return s;
  }

  std::vector<AmplitudeResult>
  analyse_twist_series(const std::string &series_csv,
                       const std::vector<dem::TwistSegment> &segments,
                       const unsigned int cycles, const unsigned int harmonics)
  {
    return analyse_twist_series(read_twist_series(series_csv), segments, cycles,
                                harmonics, series_csv);
  }

  std::vector<AmplitudeResult>
  analyse_twist_series(const TwistSeries &s,
                       const std::vector<dem::TwistSegment> &segments,
                       const unsigned int cycles, const unsigned int harmonics,
                       const std::string &series_csv)
  {
    std::vector<AmplitudeResult> out;
    for (const auto &seg : segments)
      {
        AmplitudeResult r;
        r.amplitude_percent = seg.amplitude_percent;
        r.period = seg.period;
        r.transit_time = seg.transit_time;
        r.inertial_number = seg.inertial_number;
        const double t0 = seg.t_start, t1 = seg.t_start + cycles * seg.period;
        LoopSeries ls;
        ls.source = series_csv;
        std::vector<double> ls_top, ls_base, ls_membrane;
        for (std::size_t k = 0; k < s.time.size(); ++k)
          if (s.time[k] >= t0 - 1e-12 && s.time[k] <= t1 + 1e-12)
            {
              ls.time.push_back(s.time[k]);
              ls.gamma.push_back(s.gamma[k]);
              ls.tau.push_back(s.tau[k]);
              ls_top.push_back(s.top[k]);
              ls_base.push_back(s.base[k]);
              if (k < s.membrane.size())
                ls_membrane.push_back(s.membrane[k]);
            }
        // amplitudes in phase with the twist (offsets, drift and noise off
        // the drive frequency do not count)
        const double top =
          in_phase_amplitude(ls.time, ls_top, seg.t_start, seg.period, cycles);
        const double base =
          in_phase_amplitude(ls.time, ls_base, seg.t_start, seg.period, cycles);
        // the soil's torque balance: T_base = -T_top when quasi-static
        r.base_to_top_torque = top != 0.0 ? -base / top : NAN;
        r.membrane_to_top_torque = NAN;
        if (!ls_membrane.empty() && ls_membrane.size() == ls.time.size())
          r.membrane_to_top_torque =
            in_phase_amplitude(ls.time, ls_membrane, seg.t_start, seg.period,
                               cycles) /
            top;
        // at least 7 harmonics: the odd ones of a strongly nonlinear loop
        // are its steady shape, not unsteadiness
        r.torque_unsteadiness = unsteadiness(ls.time, ls.tau, t0, seg.period,
                                             cycles, std::max(harmonics, 7u));
        r.gamma_percent = r.modulus = r.damping_percent = NAN;
        r.modulus_first = r.damping_first_percent = NAN;
        if (ls.time.size() > 8 && ls.time.back() >= t1 - 2 * seg.period / 100)
          {
            std::vector<double> starts;
            for (unsigned int c = 0; c <= cycles; ++c)
              starts.push_back(t0 + c * seg.period);
            LoopOptions o;
            // a least-squares line in time off both signals: the slow
            // relaxation of the torque after the stage change and offsets
            o.detrend = Detrend::linear;
            o.harmonics = harmonics;
            const auto c = analyse_loops_at(ls, starts, o);
            const auto mean =
              average_cycles(c, 1, static_cast<unsigned int>(c.size()));
            r.n_cycles = static_cast<unsigned int>(c.size());
            r.gamma_percent = 100.0 * mean.gamma_amplitude;
            r.modulus = mean.secant_modulus;
            r.damping_percent = 100.0 * mean.damping_ratio;
            r.modulus_first = c.front().secant_modulus;
            r.damping_first_percent = 100.0 * c.front().damping_ratio;
            for (const auto &cycle : c)
              {
                r.cycle_modulus.push_back(cycle.secant_modulus);
                r.cycle_damping_percent.push_back(100.0 * cycle.damping_ratio);
              }
          }
        out.push_back(r);
      }
    return out;
  }

  double emt_shear_modulus(const double phi, const double z, const double gs,
                           const double nu, const double p, const bool rough)
  {
    if (rough)
      return (5.0 - 4.0 * nu) / (5.0 * (2.0 - nu)) *
             std::cbrt(3.0 * z * z * phi * phi * gs * gs * p /
                       (2.0 * M_PI * M_PI * (1.0 - nu) * (1.0 - nu)));
    const double lambda = 2.0 * gs * nu / (1.0 - 2.0 * nu);
    const double b = (1.0 / (4.0 * M_PI)) * (1.0 / gs + 1.0 / (gs + lambda));
    const double k =
      std::cbrt(3.0 * phi * phi * z * z * p / (std::pow(M_PI, 4) * b * b)) /
      6.0;
    return 0.6 * k;
  }

  DegradationCurve dem_curve(const std::vector<AmplitudeResult> &r)
  {
    DegradationCurve c;
    c.label = "DEM";
    double g0 = NAN;
    for (const auto &a : r)
      if (std::isfinite(a.modulus))
        {
          if (!std::isfinite(g0))
            g0 = a.modulus;
          c.gamma_percent.push_back(a.gamma_percent);
          c.modulus_ratio.push_back(a.modulus / g0);
          c.damping_percent.push_back(a.damping_percent);
        }
    return c;
  }

  namespace
  {
    // results.csv: one row per amplitude
    void write_results_csv(const std::string &out,
                           const std::vector<AmplitudeResult> &r)
    {
      CsvWriter f(out + "/results.csv",
                  "amplitude commanded [%],gamma measured [%],G mean of cycles "
                  "[Pa],D mean [%],G cycle 1 [Pa],D cycle 1 [%],base/top "
                  "torque in phase torque [-],period [s],transit time [s],"
                  "inertial number [-],cycles [-],membrane/top torque in "
                  "phase (NaN: no coupled membrane) [-]",
                  {"amplitude", "gamma", "G", "D", "G_first", "D_first",
                   "base_to_top", "period", "transit", "inertial", "cycles",
                   "membrane_to_top"},
                  8);
      for (const auto &a : r)
        f.row(a.amplitude_percent, a.gamma_percent, a.modulus,
              a.damping_percent, a.modulus_first, a.damping_first_percent,
              a.base_to_top_torque, a.period, a.transit_time, a.inertial_number,
              a.n_cycles, a.membrane_to_top_torque);
      f.close();
    }

    // the lab curve of the chosen test and frequency, and its Gmax [MPa]
    DegradationCurve lab_curve(const std::string &lab_csv,
                               const dem::TorsionTestParameters &t,
                               double &lab_gmax)
    {
      DegradationCurve lab;
      lab.label = t.lab_test;
      if (fs::exists(lab_csv))
        {
          LabSelection sel;
          sel.test_id = t.lab_test;
          sel.frequency_hz = t.lab_frequency;
          auto rec = select(load_lab_tests(lab_csv), sel);
          std::sort(rec.begin(), rec.end(), [](const auto &a, const auto &b) {
            return a.gamma_percent < b.gamma_percent;
          });
          for (const auto &x : rec)
            {
              lab.gamma_percent.push_back(x.gamma_percent);
              lab.modulus_ratio.push_back(x.modulus_ratio);
              lab.damping_percent.push_back(x.damping_percent);
              if (!std::isfinite(lab_gmax) && x.modulus_ratio > 0.0)
                lab_gmax = x.modulus_mpa / x.modulus_ratio;
            }
        }
      return lab;
    }

    // comparison.csv (residuals per band) and lab_curve.csv
    void write_comparison_tables(const std::string &out,
                                 const dem::TorsionTestParameters &t,
                                 const std::vector<BandResidual> &res,
                                 const DegradationCurve &lab)
    {
      {
        CsvWriter f(out + "/comparison.csv",
                    "residuals DEM - lab per strain band (log-strain "
                    "interpolation of the DEM curve at the lab strains)",
                    {"band", "points", "rms_G_over_G0",
                     "rms_D_percent_points"});
        for (const auto &b : res)
          f.row(b.band, b.n_points, b.rms_modulus_ratio, b.rms_damping);
        f.close();
      }
      {
        std::ostringstream comment;
        comment << t.lab_test << " at " << t.lab_frequency << " Hz";
        CsvWriter f(out + "/lab_curve.csv", comment.str(),
                    {"gamma", "G_over_G0", "D"});
        for (std::size_t k = 0; k < lab.gamma_percent.size(); ++k)
          f.row(lab.gamma_percent[k], lab.modulus_ratio[k],
                lab.damping_percent[k]);
        f.close();
      }
    }
  } // namespace

  void write_twist_report(
    const std::string &out, const std::vector<AmplitudeResult> &r,
    const dem::TorsionTestParameters &t, const std::string &lab_csv,
    const std::string &specimen_summary, const std::string &script_dir,
    const std::string &extra_sections, const unsigned int threads)
  {
    fs::create_directories(out);
    write_results_csv(out, r);
    const DegradationCurve dem = dem_curve(r);
    double lab_gmax = NAN;
    const DegradationCurve lab = lab_curve(lab_csv, t, lab_gmax);
    StrainBands bands;
    std::vector<BandResidual> res;
    if (lab.gamma_percent.size() >= 2 && dem.gamma_percent.size() >= 2)
      res = compare_curves(lab, dem, bands, {});
    write_comparison_tables(out, t, res, lab);
    std::ostringstream md;
    md << "# Cyclic torsional shear test: DEM report\n\n"
       << "Made by " << provenance(threads)
       << " (the numbers do not depend on the threads).\n\n"
       << specimen_summary << "\n\n"
       << "Loading: " << keyword_of(dem::loading_rule_keywords, t.loading)
       << ", " << t.cycles << " cycles per amplitude"
       << (t.conditioning_cycles > 0 ?
             " (after " + std::to_string(t.conditioning_cycles) +
               " unanalysed conditioning cycles at the first)" :
             std::string())
       << "; tau = r T / J_p from the torque of the "
          "contacts between the cap's glued band and the soil, gamma = "
          "theta r / H, both at r = "
       << t.representative_radius
       << " R; G = tau_pp / gamma_pp and D = A_loop / (4 pi A_t) per cycle "
          "on its periodic fit of "
       << t.loop_harmonics
       << " harmonics (0: raw samples), averaged over the cycles "
          "(docs/theory/torsion_test.md).\n\n"
       << "| amplitude [%] | gamma [%] | G [MPa] | G/G0 | D [%] | G cycle 1 "
          "[MPa] | D cycle 1 [%] | base/top torque | membrane/top torque | "
          "period [s] | transit [s] | inertial number |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    const double g0 = dem.modulus_ratio.empty() ? NAN : r.front().modulus;
    for (const auto &a : r)
      md << "| " << format_number(a.amplitude_percent) << " | "
         << format_number(a.gamma_percent) << " | "
         << format_number(1e-6 * a.modulus) << " | "
         << format_number(a.modulus / g0) << " | "
         << format_number(a.damping_percent) << " | "
         << format_number(1e-6 * a.modulus_first) << " | "
         << format_number(a.damping_first_percent) << " | "
         << format_number(a.base_to_top_torque, 3) << " | "
         << (std::isfinite(a.membrane_to_top_torque) ?
               format_number(a.membrane_to_top_torque, 3) :
               std::string("-"))
         << " | " << format_number(a.period, 3) << " | "
         << format_number(a.transit_time, 3) << " | "
         << format_number(a.inertial_number, 3) << " |\n";
    md
      << "\nG0 (DEM, smallest amplitude) = " << format_number(1e-6 * g0)
      << " MPa; lab " << t.lab_test << " Gmax = " << format_number(lab_gmax)
      << " MPa (the study: DEM 160 MPa, lab about 130 MPa for G1; DEM 170 MPa, "
         "lab 154 MPa for G2).\n\n"
      << "## Against " << t.lab_test << " at " << t.lab_frequency
      << " Hz\n\n| band | points | RMS of G/G0 | RMS of D [pp] |\n"
         "|---|---|---|---|\n";
    for (const auto &b : res)
      md << "| " << b.band << " | " << b.n_points << " | "
         << format_number(b.rms_modulus_ratio, 3) << " | "
         << format_number(b.rms_damping, 3) << " |\n";
    if (res.empty())
      md << "| - | 0 | - | - |\n";
    md << "\nBands: small < 1e-3 %, medium 1e-3 - 1e-2 %, large > 1e-2 %; "
          "a band without lab points or DEM coverage has 0 points.\n\n"
       << extra_sections
       << "Figures: `curves.png` (G/G0 and D against the lab), `loops.png`, "
          "`profiles.png` (twist and strain along the height), "
          "`cumulative_torque.png`.\n";
    std::ofstream(out + "/report.md") << md.str();
    const std::string python =
      fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string command =
      python + " \"" + script_dir + "/plot_run.py\" \"" + out + "\"";
    if (std::system(command.c_str()) != 0)
      throw InputError("the plot script failed: " + command);
  }
} // namespace torshear::coupling
