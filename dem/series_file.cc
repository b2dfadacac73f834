#include "dem/series_file.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace torshear::dem
{
  void truncate_series(const std::string &file, const double t_end)
  {
    std::ifstream in(file);
    std::vector<std::string> keep;
    std::string line;
    bool header = false;
    long n_commas = 0;
    while (std::getline(in, line))
      {
        if (line.empty() || line[0] == '#' || !header)
          {
            if (!line.empty() && line[0] != '#')
              {
                header = true;
                n_commas = std::count(line.begin(), line.end(), ',');
              }
            keep.push_back(line);
            continue;
          }
        // a row cut by a kill has fewer fields: drop it with the rows
        // written after the checkpoint. Times are printed to 12 digits
        // (relative error up to 5e-12): the row at the checkpoint's own
        // time must be kept though its printed time may be above it (the
        // next row is at least a step later, 1e-9 relative and more)
        if (std::count(line.begin(), line.end(), ',') == n_commas &&
            std::strtod(line.c_str(), nullptr) <= t_end * (1.0 + 2e-11))
          keep.push_back(line);
      }
    in.close();
    std::ofstream out(file, std::ios::trunc);
    for (const auto &l : keep)
      out << l << '\n';
  }

  void open_series(std::ofstream &f, const std::string &file,
                   const std::string &header, const bool restart,
                   const double t)
  {
    if (restart && std::filesystem::exists(file))
      {
        truncate_series(file, t);
        f.open(file, std::ios::app);
      }
    else
      {
        f.open(file);
        f << header;
      }
    f.precision(12);
  }
} // namespace torshear::dem
