#include "coupling/analysis/hysteresis_loops.h"

#include "coupling/analysis/loop_smoothing.h"

#include "common/csv_table.h"
#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace torshear::coupling
{
  namespace internal
  {
    void check_finite(const LoopSeries &s)
    {
      if (s.time.size() != s.gamma.size() || s.time.size() != s.tau.size())
        throw InputError(s.source + ": time, gamma and tau differ in length.");
      if (s.time.size() < 3)
        throw InputError(s.source + ": " + std::to_string(s.time.size()) +
                         " samples; a loop needs at least one full cycle.");
      for (std::size_t k = 0; k < s.time.size(); ++k)
        if (!std::isfinite(s.time[k]) || !std::isfinite(s.gamma[k]) ||
            !std::isfinite(s.tau[k]))
          throw InputError(s.source + ": sample " + std::to_string(k + 1) +
                           " is not finite.");
      for (std::size_t k = 1; k < s.time.size(); ++k)
        if (!(s.time[k] > s.time[k - 1]))
          throw InputError(s.source + ": time is not increasing at sample " +
                           std::to_string(k + 1) + ".");
    }

    /** Least-squares line a + b t of v. */
    void fit_line(const std::vector<double> &t, const std::vector<double> &v,
                  double &a, double &b)
    {
      const double n = static_cast<double>(t.size());
      double st = 0, sv = 0, stt = 0, stv = 0;
      for (std::size_t k = 0; k < t.size(); ++k)
        {
          st += t[k];
          sv += v[k];
          stt += t[k] * t[k];
          stv += t[k] * v[k];
        }
      const double den = n * stt - st * st;
      b = den != 0.0 ? (n * stv - st * sv) / den : 0.0;
      a = (sv - b * st) / n;
    }

    void detrend(LoopSeries &s, const LoopOptions &o)
    {
      if (o.detrend == Detrend::none)
        return;
      if (o.detrend == Detrend::linear)
        {
          for (auto *v : {&s.gamma, &s.tau})
            {
              double a, b;
              fit_line(s.time, *v, a, b);
              for (std::size_t k = 0; k < v->size(); ++k)
                (*v)[k] -= a + b * s.time[k];
            }
          return;
        }
      // mean of the lead-in (whole record if lead_in = 0)
      const double t_end =
        o.lead_in > 0.0 ? s.time.front() + o.lead_in : s.time.back();
      for (auto *v : {&s.gamma, &s.tau})
        {
          double sum = 0.0;
          std::size_t n = 0;
          for (std::size_t k = 0; k < v->size() && s.time[k] <= t_end; ++k)
            {
              sum += (*v)[k];
              ++n;
            }
          const double mean = n > 0 ? sum / n : 0.0;
          for (double &x : *v)
            x -= mean;
        }
    }

    double polygon_area(const std::vector<double> &x,
                        const std::vector<double> &y)
    {
      // eq. (3): shoelace formula of the closed polygon
      double a = 0.0;
      const std::size_t n = x.size();
      for (std::size_t k = 0; k < n; ++k)
        {
          const std::size_t m = (k + 1) % n;
          a += x[k] * y[m] - x[m] * y[k];
        }
      return 0.5 * std::abs(a);
    }

    /** One loop from sample b to sample e (exclusive), eqs. (1)-(4). */
    CycleResult evaluate_loop(const LoopSeries &s, const std::size_t b,
                              const std::size_t e, const unsigned int cycle)
    {
      std::vector<double> g(s.gamma.begin() + b, s.gamma.begin() + e);
      std::vector<double> t(s.tau.begin() + b, s.tau.begin() + e);
      const auto [gmin, gmax] = std::minmax_element(g.begin(), g.end());
      const auto [tmin, tmax] = std::minmax_element(t.begin(), t.end());
      CycleResult r;
      r.cycle = cycle;
      r.t_start = s.time[b];
      r.t_end = s.time[std::min(e, s.time.size() - 1)];
      r.n_samples = static_cast<unsigned int>(e - b);
      const double gamma_pp = *gmax - *gmin;
      const double tau_pp = *tmax - *tmin;
      r.gamma_amplitude = 0.5 * gamma_pp;
      r.tau_amplitude = 0.5 * tau_pp;
      // eq. (1): secant modulus from peak-to-peak values
      r.secant_modulus = tau_pp / gamma_pp;
      r.loop_area = internal::polygon_area(g, t);
      // eq. (2): triangle under the secant from the origin to the loop tip
      // (the stress at the strain extremes)
      const double tau_tip = 0.5 * (t[gmax - g.begin()] - t[gmin - g.begin()]);
      r.triangle_area = 0.5 * r.gamma_amplitude * std::abs(tau_tip);
      // eq. (4)
      r.damping_ratio = r.loop_area / (4.0 * M_PI * r.triangle_area);
      return r;
    }
  } // namespace internal

  std::vector<CycleResult> analyse_loops(const LoopSeries &input,
                                         const LoopOptions &options)
  {
    internal::check_finite(input);
    LoopSeries s = input;
    internal::detrend(s, options);

    // Robust amplitude: half the distance between the 2nd and 98th
    // percentiles of gamma.
    std::vector<double> sorted = s.gamma;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const double amplitude =
      0.5 * (sorted[(98 * (n - 1)) / 100] - sorted[(2 * (n - 1)) / 100]);
    if (!(amplitude > 0.0))
      throw InputError(input.source +
                       ": the strain has no reversal (constant signal).");
    const double band = options.crossing_band * amplitude;

    // Up-crossings with hysteresis: armed below -band, fired above +band;
    // the crossing instant is the last zero crossing before firing.
    std::vector<std::size_t> starts;
    bool armed = false;
    std::size_t last_zero = 0;
    for (std::size_t k = 1; k < n; ++k)
      {
        if (s.gamma[k - 1] < 0.0 && s.gamma[k] >= 0.0)
          last_zero = k;
        if (s.gamma[k] < -band)
          armed = true;
        else if (armed && s.gamma[k] > band)
          {
            starts.push_back(last_zero);
            armed = false;
          }
      }
    if (starts.size() < 2)
      throw InputError(input.source + ": " +
                       (starts.empty() ? std::string("no strain reversal") :
                                         std::string("fewer than one full "
                                                     "cycle")) +
                       " found (" + std::to_string(starts.size()) +
                       " up-crossings of the detrended strain).");

    std::vector<CycleResult> cycles;
    for (std::size_t c = 0; c + 1 < starts.size(); ++c)
      cycles.push_back(
        internal::evaluate_loop(s, starts[c], starts[c + 1],
                                static_cast<unsigned int>(c + 1)));
    return cycles;
  }

  std::vector<CycleResult>
  analyse_loops_at(const LoopSeries &input,
                   const std::vector<double> &cycle_starts,
                   const LoopOptions &options)
  {
    internal::check_finite(input);
    LoopSeries s = input;
    internal::detrend(s, options);
    std::vector<std::size_t> idx;
    for (const double t0 : cycle_starts)
      {
        const auto it = std::lower_bound(s.time.begin(), s.time.end(),
                                         t0 - 1e-12 * std::abs(t0));
        idx.push_back(static_cast<std::size_t>(it - s.time.begin()));
      }
    std::vector<CycleResult> cycles;
    for (std::size_t c = 0; c + 1 < idx.size(); ++c)
      if (idx[c + 1] > idx[c] + 3 && idx[c + 1] <= s.time.size())
        {
          const std::size_t e = std::min(idx[c + 1] + 1, s.time.size());
          if (options.harmonics == 0)
            {
              cycles.push_back(
                internal::evaluate_loop(s, idx[c], e,
                                        static_cast<unsigned int>(c + 1)));
              continue;
            }
          const auto f = periodic_fit(s, cycle_starts[c],
                                      cycle_starts[c + 1] - cycle_starts[c],
                                      options.harmonics);
          auto r = internal::evaluate_loop(f, 0, f.time.size(),
                                           static_cast<unsigned int>(c + 1));
          r.n_samples = static_cast<unsigned int>(e - idx[c]);
          cycles.push_back(r);
        }
    if (cycles.empty())
      throw InputError(input.source + ": no complete cycle between the "
                                      "given cycle start times.");
    return cycles;
  }

  CycleResult average_cycles(const std::vector<CycleResult> &cycles,
                             unsigned int first, unsigned int last)
  {
    if (cycles.empty())
      throw InputError("no complete cycle to average.");
    first = std::max(1u, first);
    last =
      std::min<unsigned int>(last, static_cast<unsigned int>(cycles.size()));
    if (last < first)
      throw InputError("cycle range [" + std::to_string(first) + ", " +
                       std::to_string(last) + "] is empty; the record has " +
                       std::to_string(cycles.size()) + " cycles.");
    CycleResult m = cycles[first - 1];
    double g = 0, d = 0, ga = 0, ta = 0;
    for (unsigned int c = first; c <= last; ++c)
      {
        g += cycles[c - 1].secant_modulus;
        d += cycles[c - 1].damping_ratio;
        ga += cycles[c - 1].gamma_amplitude;
        ta += cycles[c - 1].tau_amplitude;
      }
    const double k = last - first + 1;
    m.secant_modulus = g / k;
    m.damping_ratio = d / k;
    m.gamma_amplitude = ga / k;
    m.tau_amplitude = ta / k;
    m.t_end = cycles[last - 1].t_end;
    return m;
  }

  LoopSeries read_loop_csv(const std::string &file_name)
  {
    if (!std::filesystem::exists(file_name))
      throw InputError("cannot open the loop series '" + file_name + "'.");
    const CsvTable table =
      CsvTable::read(file_name, CsvTable::LineEnds::crlf_allowed);
    LoopSeries s;
    s.source = file_name;
    if (!table.has_column("time") || !table.has_column("gamma") ||
        !table.has_column("tau"))
      throw InputError(file_name + ": the header must name the columns "
                                   "time,gamma,tau (s, -, Pa).");
    const std::size_t columns[3] = {table.column("time"), table.column("gamma"),
                                    table.column("tau")};
    for (std::size_t r = 0; r < table.n_rows(); ++r)
      {
        s.time.push_back(table.finite_number(r, columns[0]));
        s.gamma.push_back(table.finite_number(r, columns[1]));
        s.tau.push_back(table.finite_number(r, columns[2]));
      }
    return s;
  }
} // namespace torshear::coupling
