#include "coupling/analysis/curves_report.h"

#include "common/errors.h"
#include "coupling/analysis/curve_fit.h"
#include "coupling/analysis/degradation_models.h"
#include "coupling/analysis/hysteresis_loops.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace torshear::coupling
{
  namespace internal
  {
    std::vector<BandSpread>
    pool(const std::vector<std::vector<BandSpread>> &parts,
         const StrainBands &bands)
    {
      std::vector<BandSpread> out(bands.n_bands());
      for (unsigned int b = 0; b < bands.n_bands(); ++b)
        {
          out[b].band = bands.names[b];
          double wg = 0, wd = 0;
          for (const auto &p : parts)
            {
              wg +=
                p[b].n_points * p[b].sd_modulus_ratio * p[b].sd_modulus_ratio;
              wd += p[b].n_points * p[b].sd_damping * p[b].sd_damping;
              out[b].n_points += p[b].n_points;
            }
          if (out[b].n_points > 0)
            {
              out[b].sd_modulus_ratio = std::sqrt(wg / out[b].n_points);
              out[b].sd_damping = std::sqrt(wd / out[b].n_points);
            }
        }
      return out;
    }

    std::string frequency_label(const double f)
    {
      if (std::isnan(f))
        return "RC";
      std::ostringstream s;
      s << f;
      return s.str();
    }
  } // namespace internal

  DegradationCurve to_curve(const std::vector<LabRecord> &records)
  {
    DegradationCurve c;
    if (records.empty())
      return c;
    c.label = records.front().test_id + " " +
              internal::frequency_label(records.front().frequency_hz) + " Hz";
    for (const auto &r : records)
      {
        c.gamma_percent.push_back(r.gamma_percent);
        c.modulus_ratio.push_back(r.modulus_ratio);
        c.damping_percent.push_back(r.damping_percent);
      }
    return c;
  }

  NoiseFloor noise_floor(const std::vector<LabRecord> &records,
                         const std::vector<std::string> &tests,
                         const StrainBands &bands)
  {
    NoiseFloor n;
    std::vector<std::vector<BandSpread>> by_frequency, by_replicate;
    std::map<std::string, std::vector<DegradationCurve>> at_frequency;
    for (const auto &t : tests)
      {
        LabSelection s;
        s.test_id = t;
        const auto curves = split_curves(select(records, s));
        if (curves.empty())
          throw InputError("'curves/noise tests' names '" + t +
                           "', which is not in the lab data.");
        std::vector<DegradationCurve> dc;
        for (const auto &c : curves)
          {
            dc.push_back(to_curve(c));
            at_frequency[internal::frequency_label(c.front().frequency_hz)]
              .push_back(dc.back());
          }
        by_frequency.push_back(spread_between(dc, bands));
      }
    for (const auto &f : at_frequency)
      if (f.second.size() >= 2)
        by_replicate.push_back(spread_between(f.second, bands));
    n.frequency = internal::pool(by_frequency, bands);
    n.replicate = by_replicate.empty() ?
                    std::vector<BandSpread>(bands.n_bands()) :
                    internal::pool(by_replicate, bands);
    n.combined.resize(bands.n_bands());
    for (unsigned int b = 0; b < bands.n_bands(); ++b)
      {
        n.replicate[b].band = n.combined[b].band = bands.names[b];
        n.combined[b].n_points =
          n.frequency[b].n_points + n.replicate[b].n_points;
        n.combined[b].sd_modulus_ratio =
          std::hypot(n.frequency[b].sd_modulus_ratio,
                     n.replicate[b].sd_modulus_ratio);
        n.combined[b].sd_damping =
          std::hypot(n.frequency[b].sd_damping, n.replicate[b].sd_damping);
      }
    return n;
  }

  namespace
  {
    /** The fits of one lab test (every frequency pooled). */
    struct TestFits
    {
      std::string test;
      std::vector<std::vector<LabRecord>> curves;
      std::vector<DegradationFit> fits;
      double stress_ratio;
    };

    /** Writes the report's files into one directory; keeps their names. */
    class TableWriter
    {
    public:
      explicit TableWriter(const std::string &directory)
        : directory_(directory)
      {}
      std::ofstream open(const std::string &name)
      {
        written_.push_back(directory_ + "/" + name);
        std::ofstream f(written_.back());
        f.precision(8);
        return f;
      }
      const std::vector<std::string> &written() const { return written_; }

    private:
      std::string directory_;
      std::vector<std::string> written_;
    };

    std::string fmt(const double v)
    {
      std::ostringstream s;
      s.precision(4);
      s << v;
      return s.str();
    }

    /** Extra figures: files must exist; loop records must analyse cleanly. */
    std::vector<std::pair<std::string, std::string>>
    extra_figures(const CurvesParameters &p)
    {
      std::vector<std::pair<std::string, std::string>> extras;
      auto resolve = [&](const std::string &f) {
        return f.empty() || f[0] == '/' ? f : p.input_directory + "/" + f;
      };
      for (const auto &f : p.loop_series)
        {
          analyse_loops(read_loop_csv(resolve(f))); // throws on a bad record
          extras.emplace_back("loops", resolve(f));
        }
      for (const auto &f : p.height_profiles)
        extras.emplace_back("height", resolve(f));
      for (const auto &f : p.torque_profiles)
        extras.emplace_back("torque", resolve(f));
      for (const auto &e : extras)
        if (!std::ifstream(e.second))
          throw InputError("cannot open '" + e.second + "' ('curves/" +
                           (e.first == "loops"  ? "loop series" :
                            e.first == "height" ? "height profiles" :
                                                  "torque profiles") +
                           "').");
      return extras;
    }

    /** Every test's fits, computed before any file is written. */
    std::vector<TestFits> fit_tests(const CurvesParameters &p,
                                    const std::vector<LabRecord> &records,
                                    const std::string &lab_file)
    {
      std::vector<TestFits> all;
      for (const auto &t : p.tests)
        {
          LabSelection s;
          s.test_id = t;
          TestFits tf;
          tf.test = t;
          tf.curves = split_curves(select(records, s));
          if (tf.curves.empty())
            throw InputError("'curves/tests' names '" + t +
                             "', which is not in '" + lab_file + "'.");
          tf.stress_ratio = tf.curves.front().front().confinement_kpa * 1.0e3 /
                            atmospheric_pressure;
          std::vector<double> g, r, d;
          for (const auto &c : tf.curves)
            for (const auto &rec : c)
              {
                g.push_back(rec.gamma_percent);
                r.push_back(rec.modulus_ratio);
                d.push_back(rec.damping_percent);
              }
          for (const auto &m : p.models)
            tf.fits.push_back(fit_degradation(m, g, r, d, tf.stress_ratio));
          all.push_back(tf);
        }
      return all;
    }

    void
    write_extras(TableWriter &w, const CurvesParameters &p,
                 const std::vector<std::pair<std::string, std::string>> &extras)
    {
      namespace fs = std::filesystem;
      auto f = w.open("extra_figures.csv");
      f << "kind,file\n";
      for (const auto &e : extras)
        f << e.first << ','
          << fs::relative(fs::absolute(e.second),
                          fs::absolute(p.output_directory))
               .string()
          << '\n';
    }

    void write_lab_points(TableWriter &w, const std::vector<TestFits> &all)
    {
      auto f = w.open("lab_points.csv");
      f << "# lab points of the selected tests (data/lab/README.md)\n"
           "test,frequency_Hz,gamma_percent,G_over_G0,damping_percent,G_MPa,"
           "flags\n";
      for (const auto &tf : all)
        for (const auto &c : tf.curves)
          for (const auto &r : c)
            {
              std::string flags;
              for (const auto &fl : r.flags)
                flags += (flags.empty() ? "" : "; ") + fl;
              f << r.test_id << ',' << internal::frequency_label(r.frequency_hz)
                << ',' << r.gamma_percent << ',' << r.modulus_ratio << ','
                << r.damping_percent << ',' << r.modulus_mpa << ",\"" << flags
                << "\"\n";
            }
    }

    void write_model_curves(TableWriter &w, const std::vector<TestFits> &all)
    {
      auto f = w.open("model_curves.csv");
      f << "# fitted curves; gamma and damping in percent\n"
           "test,model,gamma_percent,G_over_G0,damping_percent\n";
      for (const auto &tf : all)
        for (const auto &fit : tf.fits)
          for (int e = -50; e <= 0; ++e)
            {
              const double gamma = std::pow(10.0, e / 10.0);
              double r, d;
              evaluate_fit(fit, gamma, r, d);
              f << tf.test << ',' << fit.model_name() << ',' << gamma << ','
                << r << ',' << d << '\n';
            }
    }

    // fits.csv and the first table of fits.md (returned open for the rest)
    std::ofstream write_fits(TableWriter &w, const std::vector<TestFits> &all)
    {
      auto f = w.open("fits.csv");
      auto md = w.open("fits.md");
      f << "test,model,parameter,value,standard_error,at_bound,stop,"
           "rms_G_over_G0,rms_damping_percent\n";
      md << "# Fitted degradation models\n\nLeast squares on G/G0 "
            "(absolute) then D (percentage points), all frequencies of a "
            "test pooled; standard errors from the linearised covariance of "
            "the parameters not at a bound (a parameter at its bound is "
            "fixed by the bound, not by the data, and has none). Menq: a "
            "from its pressure law, b at N = 10. Stop: converged (the cost "
            "no longer falls), no_descent (no step lowers it: a minimum to "
            "the Jacobian's accuracy, or a bound), iteration_limit (still "
            "falling: not a result).\n\n"
         << "| test | model | parameters (value +- standard error) | RMS "
            "G/G0 [-] | RMS D [%] | stop (G/G0, D) |\n"
            "|---|---|---|---|---|---|\n";
      for (const auto &tf : all)
        for (const auto &fit : tf.fits)
          {
            const auto values = fit.all_parameters();
            std::vector<double> errors = fit.modulus.standard_errors;
            errors.insert(errors.end(), fit.damping.standard_errors.begin(),
                          fit.damping.standard_errors.end());
            std::vector<bool> bound = fit.modulus.at_bound;
            bound.insert(bound.end(), fit.damping.at_bound.begin(),
                         fit.damping.at_bound.end());
            const std::size_t n_modulus = fit.modulus.parameters.size();
            std::string cell;
            for (std::size_t k = 0; k < values.size(); ++k)
              {
                const FitResult &part =
                  k < n_modulus ? fit.modulus : fit.damping;
                f << tf.test << ',' << fit.model_name() << ",\"" << fit.names[k]
                  << "\"," << values[k] << ',' << errors[k] << ',' << bound[k]
                  << ',' << keyword_of(fit_stop_keywords, part.stop) << ','
                  << fit.modulus.rms_residual << ',' << fit.damping.rms_residual
                  << '\n';
                cell +=
                  (k ? "; " : "") + fit.names[k] + " = " + fmt(values[k]) +
                  (bound[k] ? " (at its bound)" : " +- " + fmt(errors[k]));
              }
            md << "| " << tf.test << " | " << fit.model_name() << " | " << cell
               << " | " << fmt(fit.modulus.rms_residual) << " | "
               << fmt(fit.damping.rms_residual) << " | "
               << keyword_of(fit_stop_keywords, fit.modulus.stop) << ", "
               << keyword_of(fit_stop_keywords, fit.damping.stop) << " |\n";
          }
      return md;
    }

    void write_residuals(TableWriter &w, const std::vector<TestFits> &all,
                         const StrainBands &bands, const NoiseFloor &noise,
                         std::ofstream &md)
    {
      md << "\n# Residuals per strain band (model - lab), normalised by the "
            "noise floor\n\n| test | frequency [Hz] | model | band | n | RMS "
            "G/G0 | RMS D [%] | RMS/noise G/G0 | RMS/noise D | significant "
            "|\n|---|---|---|---|---|---|---|---|---|---|\n";
      auto r = w.open("residuals.csv");
      r << "test,frequency_Hz,model,band,n_points,rms_G_over_G0,"
           "rms_damping_percent,normalised_G,normalised_D,significant\n";
      for (const auto &tf : all)
        for (const auto &fit : tf.fits)
          {
            DegradationCurve model;
            model.label = fit.model_name();
            for (int e = -120; e <= 20; ++e) // 1e-6 % ... 10 %
              {
                double gr, dr;
                const double gamma = std::pow(10.0, e / 20.0);
                evaluate_fit(fit, gamma, gr, dr);
                model.gamma_percent.push_back(gamma);
                model.modulus_ratio.push_back(gr);
                model.damping_percent.push_back(dr);
              }
            for (const auto &c : tf.curves)
              for (const auto &b :
                   compare_curves(to_curve(c), model, bands, noise.combined))
                {
                  if (b.n_points == 0)
                    continue;
                  const std::string freq =
                    internal::frequency_label(c.front().frequency_hz);
                  r << tf.test << ',' << freq << ',' << fit.model_name() << ','
                    << b.band << ',' << b.n_points << ',' << b.rms_modulus_ratio
                    << ',' << b.rms_damping << ',' << b.normalised_modulus
                    << ',' << b.normalised_damping << ','
                    << (b.significant ? "yes" : "no") << '\n';
                  md << "| " << tf.test << " | " << freq << " | "
                     << fit.model_name() << " | " << b.band << " | "
                     << b.n_points << " | " << fmt(b.rms_modulus_ratio) << " | "
                     << fmt(b.rms_damping) << " | " << fmt(b.normalised_modulus)
                     << " | " << fmt(b.normalised_damping) << " | "
                     << (b.significant ? "yes" : "no") << " |\n";
                }
          }
    }

    void write_noise_table(TableWriter &w, const NoiseFloor &noise,
                           std::ofstream &md)
    {
      md << "\n# Noise floor (pooled SD between curves)\n\n| kind | band | "
            "grid points | SD G/G0 [-] | SD D [%] |\n|---|---|---|---|---|\n";
      auto nf = w.open("noise_floor.csv");
      nf << "kind,band,grid_points,sd_G_over_G0,sd_damping_percent\n";
      const std::pair<const char *, const std::vector<BandSpread> *> kinds[3] =
        {{"frequency", &noise.frequency},
         {"replicate", &noise.replicate},
         {"combined", &noise.combined}};
      for (const auto &k : kinds)
        for (const auto &b : *k.second)
          {
            nf << k.first << ',' << b.band << ',' << b.n_points << ','
               << b.sd_modulus_ratio << ',' << b.sd_damping << '\n';
            md << "| " << k.first << " | " << b.band << " | " << b.n_points
               << " | " << fmt(b.sd_modulus_ratio) << " | " << fmt(b.sd_damping)
               << " |\n";
          }
    }
  } // namespace

  std::vector<std::string> write_curves_report(const CurvesParameters &p,
                                               const std::string &plot_script)
  {
    p.validate();
    const std::string lab_file = p.lab_data.empty() || p.lab_data[0] == '/' ?
                                   p.lab_data :
                                   p.input_directory + "/" + p.lab_data;
    const auto records = load_lab_tests(lab_file);
    StrainBands bands;
    bands.edges = p.band_edges;
    if (bands.edges.size() != 2)
      {
        bands.names.clear();
        for (unsigned int b = 0; b <= bands.edges.size(); ++b)
          bands.names.push_back("band " + std::to_string(b + 1));
      }
    const NoiseFloor noise = noise_floor(records, p.noise_tests, bands);
    const auto extras = extra_figures(p);
    // Everything is computed first; files are written only afterwards.
    const std::vector<TestFits> all = fit_tests(p, records, lab_file);

    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(p.output_directory, ec);
    if (ec)
      throw InputError("cannot create '" + p.output_directory +
                       "': " + ec.message());
    TableWriter w(p.output_directory);
    write_extras(w, p, extras);
    write_lab_points(w, all);
    write_model_curves(w, all);
    {
      auto md = write_fits(w, all);
      write_residuals(w, all, bands, noise, md);
      write_noise_table(w, noise, md);
    }
    if (p.plot)
      {
        const std::string python =
          fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
        const std::string command =
          python + " \"" + plot_script + "\" \"" + p.output_directory + "\"";
        if (std::system(command.c_str()) != 0)
          throw InputError("the plot script failed: " + command);
      }
    return w.written();
  }
} // namespace torshear::coupling
