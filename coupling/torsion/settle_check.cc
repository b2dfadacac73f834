#include "coupling/torsion/settle_check.h"

#include "common/csv_table.h"
#include "coupling/torsion/profile_lockin.h"
#include "dem/specimen/rest.h"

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
    /** The rows of strip_twist.csv in [from, to]: times and strip twists. */
    void strips_between(const std::string &file, const double from,
                        const double to, std::vector<double> &t,
                        std::vector<std::vector<double>> &strips)
    {
      if (!std::filesystem::exists(file))
        return;
      const CsvTable table = CsvTable::read(file);
      const std::size_t n = table.columns().size() - 1;
      strips.assign(n, {});
      const double tol = 1e-9 * (to - from);
      for (std::size_t r = 0; r < table.n_rows(); ++r)
        {
          const double time = table.number(r, std::size_t(0));
          if (time < from - tol || time > to + tol)
            continue;
          t.push_back(time);
          for (std::size_t c = 0; c < n; ++c)
            strips[c].push_back(table.number(r, c + 1));
        }
    }
  } // namespace

  SettleCheck settle_check(const std::string &directory,
                           const std::vector<dem::TwistSegment> &segments,
                           const double start_time, const unsigned int cycles)
  {
    SettleCheck c;
    c.drift = c.in_phase = c.ratio = NAN;
    if (segments.empty() || !(segments.front().period > 0.0))
      return c;
    const auto &first = segments.front();
    c.to = first.drive_start;
    const double settle = (c.to - start_time) / first.period;
    c.periods =
      std::min<unsigned int>(std::max(1u, cycles),
                             static_cast<unsigned int>(settle + 1e-9));
    if (c.periods == 0)
      return c;
    c.from = c.to - c.periods * first.period;
    std::vector<double> t;
    std::vector<std::vector<double>> strips;
    strips_between(directory + "/strip_twist.csv", c.from, c.to, t, strips);
    if (t.size() < 5 || strips.empty())
      return c;
    c.drift = c.in_phase = 0.0;
    for (const auto &y : strips)
      {
        c.drift = std::max(c.drift, std::abs(y.back() - y.front()));
        const double a =
          in_phase_amplitude(t, y, c.from, first.period, c.periods);
        c.in_phase = std::max(c.in_phase, std::abs(a));
      }
    c.ratio = c.in_phase / first.theta0;
    return c;
  }

  std::string settle_summary(const SettleCheck &c, const std::string &rest_csv)
  {
    std::ostringstream s;
    s.precision(3);
    if (!rest_csv.empty())
      {
        const auto o = dem::read_rest_outcome(rest_csv);
        s << "Rest before the test: " << o.end_time - o.start_time
          << " s with the cap held, checked every first-amplitude period ("
          << o.windows << (o.windows == 1 ? " window" : " windows")
          << "); the largest strip drift over the last window " << o.drift
          << " rad, limit " << o.limit << " rad: "
          << (o.at_rest ? "at rest." :
                          "NOT at rest by 'rest max time' (the test started "
                          "on a creeping specimen).")
          << ' ';
      }
    if (std::isfinite(c.ratio))
      {
        s << "Over the " << c.periods << " first-amplitude period"
          << (c.periods == 1 ? "" : "s")
          << " before its drive a strip's twist changed by up to " << c.drift
          << " rad; analysed as the profile is (offset and linear drift "
             "removed, the part in phase with the drive kept), that creep "
             "would put up to "
          << c.in_phase << " rad, " << c.ratio
          << " times that amplitude's top twist, into a strip's twist";
        if (c.ratio > creep_limit)
          s << ": **the specimen was still creeping** when the test began "
               "(above "
            << creep_limit
            << "). Check the smallest amplitude's twist profile (its R^2) and "
               "rest the specimen longer ('settle time' or 'rest max time', "
               "docs/theory/torsion_test.md).";
        else
          s << " (at most " << creep_limit << ": at rest for the profile).";
      }
    else
      s << "The settle time before the first drive is shorter than one of "
           "its periods (or has no recorded rows): the creep was not "
           "checked.";
    return s.str();
  }
} // namespace torshear::coupling
