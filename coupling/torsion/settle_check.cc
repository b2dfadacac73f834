#include "coupling/torsion/settle_check.h"

#include "common/csv_table.h"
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
    /** The strip twists of the row of strip_twist.csv nearest to t. */
    std::vector<double> strips_at(const std::string &file, const double t,
                                  double &t_row)
    {
      std::vector<double> best;
      if (!std::filesystem::exists(file))
        return best;
      const CsvTable table = CsvTable::read(file);
      double best_gap = INFINITY;
      for (std::size_t r = 0; r < table.n_rows(); ++r)
        {
          const double time = table.number(r, std::size_t(0));
          if (std::abs(time - t) < best_gap)
            {
              best_gap = std::abs(time - t);
              t_row = time;
              best.clear();
              for (std::size_t c = 1; c < table.columns().size(); ++c)
                best.push_back(table.number(r, c));
            }
        }
      return best;
    }
  } // namespace

  SettleCheck settle_check(const std::string &directory,
                           const std::vector<dem::TwistSegment> &segments,
                           const double start_time)
  {
    SettleCheck c;
    c.drift = NAN;
    c.ratio = NAN;
    if (segments.empty())
      return c;
    const auto &first = segments.front();
    const double to = first.drive_start;
    const double from = std::max(start_time, to - first.period);
    if (!(to > from))
      return c;
    const std::string file = directory + "/strip_twist.csv";
    const auto a = strips_at(file, from, c.from);
    const auto b = strips_at(file, to, c.to);
    if (a.empty() || a.size() != b.size() || !(c.to > c.from))
      return c;
    c.drift = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j)
      c.drift = std::max(c.drift, std::abs(b[j] - a[j]));
    c.ratio = c.drift / first.theta0;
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
    if (std::isfinite(c.drift))
      {
        s << "Over the " << c.to - c.from
          << " s before the first amplitude's drive a strip turned by up to "
          << c.drift << " rad, " << c.ratio
          << " times that amplitude's top twist";
        if (c.ratio > 0.1)
          s << ": **the specimen was still creeping** when the test began. "
               "The in-phase amplitudes remove a drift linear in time, not "
               "one that changes within the cycles: check the smallest "
               "amplitude's twist profile, and if it is not linear rest the "
               "specimen longer ('rest max time', "
               "docs/theory/torsion_test.md).";
        else
          s << " (at most 0.1: at rest).";
      }
    return s.str();
  }
} // namespace torshear::coupling
