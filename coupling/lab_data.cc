#include "coupling/lab_data.h"

#include "dem/errors.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace torshear::coupling
{
  namespace internal
  {
    double number(const std::string &text, const std::string &where,
                  const bool allow_empty)
    {
      if (text.empty() && allow_empty)
        return std::numeric_limits<double>::quiet_NaN();
      char *end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(where + ": '" + text + "' is not a finite number.");
      return v;
    }
  } // namespace internal

  std::vector<LabRecord> load_lab_tests(const std::string &file_name)
  {
    std::ifstream in(file_name);
    if (!in)
      throw InputError("cannot open the lab data '" + file_name + "'.");
    std::string line;
    unsigned int line_number = 0;
    std::vector<LabRecord> out;
    const std::string header =
      "test_id,test_type,psd,water,confinement_kPa,frequency_Hz,point,"
      "gamma_percent,damping_percent,G_MPa,G_over_G0";
    while (std::getline(in, line))
      {
        ++line_number;
        if (!line.empty() && line.back() == '\r')
          line.pop_back();
        if (line.empty())
          continue;
        const std::string where = file_name + ":" + std::to_string(line_number);
        if (line_number == 1)
          {
            if (line != header)
              throw InputError(where + ": header '" + line + "', expected '" +
                               header + "'.");
            continue;
          }
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string item;
        while (std::getline(ss, item, ','))
          f.push_back(item);
        if (!line.empty() && line.back() == ',')
          f.push_back("");
        if (f.size() != 11)
          throw InputError(where + ": " + std::to_string(f.size()) +
                           " fields, expected 11.");
        LabRecord r;
        r.test_id = f[0];
        r.test_type = f[1];
        r.psd = f[2];
        r.water = f[3];
        r.confinement_kpa = internal::number(f[4], where, false);
        r.frequency_hz = internal::number(f[5], where, true);
        r.point = static_cast<unsigned int>(internal::number(f[6], where, false));
        r.gamma_percent = internal::number(f[7], where, false);
        r.damping_percent = internal::number(f[8], where, false);
        r.modulus_mpa = internal::number(f[9], where, false);
        r.modulus_ratio = internal::number(f[10], where, false);
        out.push_back(r);
      }
    // Flags per table (test, frequency): G0 = G of the row with G/G0 = 1.
    for (auto &curve_indices : [&]() {
           std::map<std::string, std::vector<std::size_t>> m;
           for (std::size_t i = 0; i < out.size(); ++i)
             m[out[i].test_id + "|" + std::to_string(out[i].frequency_hz)]
               .push_back(i);
           return m;
         }())
      {
        const auto &idx = curve_indices.second;
        double g0 = std::numeric_limits<double>::quiet_NaN();
        for (const auto i : idx)
          if (out[i].modulus_ratio == 1.0)
            g0 = out[i].modulus_mpa;
        for (std::size_t k = 0; k < idx.size(); ++k)
          {
            LabRecord &r = out[idx[k]];
            if (std::isnan(g0))
              r.flags.push_back("table has no row with G/G0 = 1 (G0 not "
                                "stated)");
            else if (std::abs(r.modulus_mpa / g0 - r.modulus_ratio) > 5e-4)
              r.flags.push_back("printed G/G0 " +
                                std::to_string(r.modulus_ratio) +
                                " differs from G/G0 = " +
                                std::to_string(r.modulus_mpa / g0));
            if (k > 0 && (out[idx[k]].gamma_percent - out[idx[k - 1]].gamma_percent) *
                             (out[idx[1]].gamma_percent - out[idx[0]].gamma_percent) <
                           0.0)
              r.flags.push_back("strain not monotonic in the table");
          }
      }
    return out;
  }

  std::vector<LabRecord> select(const std::vector<LabRecord> &records,
                                const LabSelection &s)
  {
    std::vector<LabRecord> out;
    for (const auto &r : records)
      {
        if (!s.test_id.empty() && r.test_id != s.test_id)
          continue;
        if (!s.test_type.empty() && r.test_type != s.test_type)
          continue;
        if (!s.psd.empty() && r.psd != s.psd)
          continue;
        if (!s.water.empty() && r.water != s.water)
          continue;
        if (!std::isnan(s.confinement_kpa) &&
            std::abs(r.confinement_kpa - s.confinement_kpa) > 1e-9)
          continue;
        if (!std::isnan(s.frequency_hz) &&
            !(std::abs(r.frequency_hz - s.frequency_hz) <= 1e-9))
          continue;
        out.push_back(r);
      }
    return out;
  }

  std::vector<std::vector<LabRecord>>
  split_curves(const std::vector<LabRecord> &records)
  {
    std::vector<std::vector<LabRecord>> curves;
    std::map<std::string, std::size_t> index;
    for (const auto &r : records)
      {
        const std::string key =
          r.test_id + "|" + std::to_string(r.frequency_hz);
        if (!index.count(key))
          {
            index[key] = curves.size();
            curves.emplace_back();
          }
        curves[index[key]].push_back(r);
      }
    for (auto &c : curves)
      std::stable_sort(c.begin(), c.end(),
                       [](const LabRecord &a, const LabRecord &b) {
                         return a.gamma_percent < b.gamma_percent;
                       });
    return curves;
  }
} // namespace torshear::coupling
