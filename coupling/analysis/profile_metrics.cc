#include "coupling/analysis/profile_metrics.h"

#include "common/csv_table.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace torshear::coupling
{
  double linear_r2(const std::vector<double> &x, const std::vector<double> &y)
  {
    const std::size_t n = std::min(x.size(), y.size());
    if (n < 3)
      return NAN;
    double sx = 0, sy = 0;
    for (std::size_t k = 0; k < n; ++k)
      {
        sx += x[k];
        sy += y[k];
      }
    const double mx = sx / n, my = sy / n;
    double sxx = 0, sxy = 0, syy = 0;
    for (std::size_t k = 0; k < n; ++k)
      {
        sxx += (x[k] - mx) * (x[k] - mx);
        sxy += (x[k] - mx) * (y[k] - my);
        syy += (y[k] - my) * (y[k] - my);
      }
    if (sxx == 0.0 || syy == 0.0)
      return NAN;
    return sxy * sxy / (sxx * syy);
  }

  double twist_band_height(const std::vector<double> &z,
                           const std::vector<double> &twist,
                           const double height, const double fraction)
  {
    if (z.size() < 2 || z.size() != twist.size())
      return NAN;
    const double top = twist.back();
    if (top == 0.0)
      return NAN;
    const double level = fraction * top;
    auto above = [&](const double v) { return v / top >= fraction; };
    if (above(twist.front()))
      return height;
    for (std::size_t k = 1; k < z.size(); ++k)
      if (above(twist[k]))
        {
          const double a = twist[k - 1], b = twist[k];
          const double s = b != a ? (level - a) / (b - a) : 0.0;
          return height - (z[k - 1] + s * (z[k] - z[k - 1]));
        }
    return NAN;
  }

  double torque_fraction(const std::vector<double> &r,
                         const std::vector<double> &t, const double at)
  {
    if (r.empty() || r.size() != t.size() || t.back() == 0.0)
      return NAN;
    std::size_t best = 0;
    for (std::size_t k = 1; k < r.size(); ++k)
      if (std::abs(r[k] - at) < std::abs(r[best] - at))
        best = k;
    return t[best] / t.back();
  }

  std::vector<std::vector<double>>
  read_columns(const std::string &file, const std::vector<std::string> &names)
  {
    std::vector<std::vector<double>> out(names.size());
    if (!std::filesystem::exists(file))
      return out;
    const CsvTable table = CsvTable::read(file);
    for (std::size_t c = 0; c < names.size(); ++c)
      out[c] = table.numbers(names[c]);
    return out;
  }

  ProfileMetrics read_profile_metrics(const std::string &directory,
                                      const unsigned int k, const double height,
                                      const double radius)
  {
    ProfileMetrics m;
    const auto p =
      read_columns(directory + "/profile_" + std::to_string(k) + ".csv",
                   {"z", "twist"});
    m.linearity_r2 = linear_r2(p[0], p[1]);
    m.band_height = twist_band_height(p[0], p[1], height);
    const auto c = read_columns(directory + "/cumulative_torque_" +
                                  std::to_string(k) + ".csv",
                                {"r", "T"});
    m.torque_ratio = torque_fraction(c[0], c[1], 0.8 * radius);
    return m;
  }
} // namespace torshear::coupling
