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

  std::string format_value(const double v, const int p)
  {
    return format_number(v, p);
  }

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
      t += (t.empty() ? "" : ", ") + k + " = " + format_value(v, 4);
    return t;
  }

  double normalised_rms(const Gap &g)
  {
    return g.n > 0 ? std::sqrt(g.chi2 / g.n) : NAN;
  }

  std::string how_to_read(const std::string &anchor)
  {
    return "(how to read it: docs/theory/gap_diagnosis.md#" + anchor + ")";
  }

  std::string yes(const bool b)
  {
    return b ? "yes" : "no";
  }

  void where_rows(std::ostringstream &md, std::ofstream &csv,
                  const std::string &target, const Gap &g)
  {
    for (const auto &t : g.terms)
      {
        if (t.n == 0)
          continue;
        const bool sig = t.chi2 > chi2_quantile_95(t.n);
        const std::string mean =
          t.quantity != "D" ?
            format_value(100.0 * (std::exp(t.mean_residual) - 1.0), 3) + " %" :
            format_value(t.mean_residual, 3) + " pp";
        md << "| " << target << " | " << t.quantity << " | " << t.band << " | "
           << t.n << " | " << mean << " | "
           << format_value(std::sqrt(t.chi2 / t.n), 3) << " | " << yes(sig)
           << " |\n";
        csv << '"' << target << "\"," << t.quantity << ',' << t.band << ','
            << t.n << ',' << t.mean_residual << ',' << t.chi2 << ','
            << std::sqrt(t.chi2 / t.n) << ',' << sig << '\n';
      }
  }

  void write_curve(std::ofstream &o, const std::string &label,
                   const std::string &kind, const std::vector<double> &g,
                   const std::vector<double> &m, const std::vector<double> &d)
  {
    for (std::size_t i = 0; i < g.size(); ++i)
      o << '"' << label << "\"," << kind << ',' << g[i] << ',' << m[i] << ','
        << d[i] << '\n';
  }
} // namespace torshear::gap::internal
