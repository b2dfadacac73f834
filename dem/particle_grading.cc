#include "dem/particle_grading.h"

#include "common/errors.h"
#include "dem/particle_insertion.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace torshear::dem
{
  std::vector<GradingRange> parse_grading(const std::string &text,
                                          const std::string &path)
  {
    std::vector<GradingRange> g;
    std::stringstream all(text);
    std::string item;
    double sum = 0.0;
    while (std::getline(all, item, ';'))
      {
        if (item.find_first_not_of(" \t") == std::string::npos)
          continue;
        std::stringstream s(item);
        GradingRange r;
        std::string extra;
        if (!(s >> r.diameter_min >> r.diameter_max >> r.mass_fraction) ||
            (s >> extra))
          throw InputError("'" + path + "' entry '" + item +
                           "' is not 'd_min d_max mass_fraction' (m, m, -).");
        if (!(r.diameter_min > 0.0) || r.diameter_max < r.diameter_min)
          throw InputError("'" + path + "' entry '" + item +
                           "': need 0 < d_min <= d_max [m].");
        if (r.mass_fraction < 0.0)
          throw InputError(
            "'" + path + "' entry '" + item +
            "': mass fraction outside the allowed range [0, 1].");
        sum += r.mass_fraction;
        g.push_back(r);
      }
    if (g.empty())
      throw InputError("'" + path +
                       "' is empty; give 'd_min d_max "
                       "mass_fraction; ...'.");
    if (std::abs(sum - 1.0) > 1e-3)
      {
        std::ostringstream m;
        m << "'" << path << "': the mass fractions sum to " << sum
          << "; allowed range [0.999, 1.001].";
        throw InputError(m.str());
      }
    return g;
  }

  namespace internal
  {
    double mean_cube(const GradingRange &r)
    {
      const double a = r.diameter_min, b = r.diameter_max;
      if (b - a < 1e-15 * b)
        return a * a * a;
      return (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a));
    }
  } // namespace internal

  std::vector<double> number_fractions(const std::vector<GradingRange> &g)
  {
    std::vector<double> n;
    for (const auto &r : g)
      n.push_back(r.mass_fraction / internal::mean_cube(r));
    const double s = std::accumulate(n.begin(), n.end(), 0.0);
    for (double &v : n)
      v /= s;
    return n;
  }

  double mean_particle_volume(const std::vector<GradingRange> &g)
  {
    const auto n = number_fractions(g);
    double v = 0.0;
    for (std::size_t k = 0; k < g.size(); ++k)
      v += n[k] * M_PI / 6.0 * internal::mean_cube(g[k]);
    return v;
  }

  std::vector<double> draw_diameters(const std::vector<GradingRange> &g,
                                     const unsigned int n,
                                     const std::uint64_t seed)
  {
    const auto f = number_fractions(g);
    std::vector<unsigned int> count(g.size());
    std::vector<std::pair<double, std::size_t>> remainder;
    unsigned int assigned = 0;
    for (std::size_t k = 0; k < g.size(); ++k)
      {
        const double exact = f[k] * n;
        count[k] = static_cast<unsigned int>(std::floor(exact));
        assigned += count[k];
        remainder.emplace_back(exact - count[k], k);
      }
    std::sort(remainder.begin(), remainder.end(),
              [](const auto &a, const auto &b) {
                return a.first != b.first ? a.first > b.first :
                                            a.second < b.second;
              });
    for (std::size_t k = 0; assigned < n; ++k, ++assigned)
      ++count[remainder[k % remainder.size()].second];
    std::uint64_t state = seed ^ 0x5DEECE66DULL;
    std::vector<double> d;
    for (std::size_t k = 0; k < g.size(); ++k)
      for (unsigned int i = 0; i < count[k]; ++i)
        d.push_back(g[k].diameter_min +
                    (g[k].diameter_max - g[k].diameter_min) * uniform01(state));
    // Fisher-Yates with the same generator
    for (std::size_t i = d.size(); i > 1; --i)
      {
        const std::size_t j =
          static_cast<std::size_t>(uniform01(state) * static_cast<double>(i));
        std::swap(d[i - 1], d[std::min(j, i - 1)]);
      }
    return d;
  }

  unsigned int count_for_void_ratio(const std::vector<GradingRange> &g,
                                    const double e, const double volume,
                                    const std::string &path)
  {
    if (e < 0.35 || e > 3.0)
      throw InputError(out_of_range_message(
        path, std::to_string(e), "-", "[0.35, 3]",
        "no random packing of spheres reaches a void ratio below 0.35."));
    return static_cast<unsigned int>(
      std::lround(volume / ((1.0 + e) * mean_particle_volume(g))));
  }
} // namespace torshear::dem
