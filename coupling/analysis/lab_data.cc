#include "coupling/analysis/lab_data.h"

#include "common/csv_table.h"
#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace torshear::coupling
{
  std::vector<LabRecord> load_lab_tests(const std::string &file_name)
  {
    if (!std::filesystem::exists(file_name))
      throw InputError("cannot open the lab data '" + file_name + "'.");
    const CsvTable table =
      CsvTable::read(file_name, CsvTable::LineEnds::crlf_allowed);
    const std::vector<std::string> header{
      "test_id",         "test_type",    "psd",      "water",
      "confinement_kPa", "frequency_Hz", "point",    "gamma_percent",
      "damping_percent", "G_MPa",        "G_over_G0"};
    if (table.columns() != header)
      {
        std::string expected;
        for (const auto &h : header)
          expected += (expected.empty() ? "" : ",") + h;
        throw InputError(file_name + ": the header must be '" + expected +
                         "'.");
      }
    std::vector<LabRecord> out;
    for (std::size_t row = 0; row < table.n_rows(); ++row)
      {
        const auto value = [&](const std::size_t c, const bool allow_empty) {
          return allow_empty && table.text(row, c).empty() ?
                   std::numeric_limits<double>::quiet_NaN() :
                   table.finite_number(row, c);
        };
        LabRecord r;
        r.test_id = table.text(row, 0);
        r.test_type = table.text(row, 1);
        r.psd = table.text(row, 2);
        r.water = table.text(row, 3);
        r.confinement_kpa = value(4, false);
        r.frequency_hz = value(5, true);
        r.point = static_cast<unsigned int>(value(6, false));
        r.gamma_percent = value(7, false);
        r.damping_percent = value(8, false);
        r.modulus_mpa = value(9, false);
        r.modulus_ratio = value(10, false);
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
              r.flags.push_back(
                "printed G/G0 " + std::to_string(r.modulus_ratio) +
                " differs from G/G0 = " + std::to_string(r.modulus_mpa / g0));
            if (k > 0 &&
                (out[idx[k]].gamma_percent - out[idx[k - 1]].gamma_percent) *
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
