#include "dem/particle_io.h"

#include "dem/errors.h"
#include "dem/material_table.h"
#include "dem/particle_arrays.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>
#include <vector>

namespace torshear::dem
{
  namespace internal
  {
    std::string trim(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t\r");
      if (b == std::string::npos)
        return "";
      const auto e = s.find_last_not_of(" \t\r");
      return s.substr(b, e - b + 1);
    }

    std::vector<std::string> split_csv(const std::string &line)
    {
      std::vector<std::string> fields;
      std::stringstream ss(line);
      std::string f;
      while (std::getline(ss, f, ','))
        fields.push_back(trim(f));
      if (!line.empty() && line.back() == ',')
        fields.push_back("");
      return fields;
    }
  } // namespace internal

  void read_particle_csv(const std::string &file_name,
                         const MaterialTable &materials, ParticleArrays &p)
  {
    std::ifstream in(file_name);
    if (!in)
      throw InputError("cannot open the particle file '" + file_name + "'.");
    std::string line;
    unsigned int line_number = 0;
    // header: first non-empty line not starting with '#'
    while (std::getline(in, line))
      {
        ++line_number;
        const std::string t = internal::trim(line);
        if (!t.empty() && t[0] != '#')
          break;
      }
    std::string header;
    for (const auto &f : internal::split_csv(internal::trim(line)))
      header += (header.empty() ? "" : ",") + f;
    if (header != particle_csv_header)
      throw InputError(file_name + ":" + std::to_string(line_number) +
                       ": the header is '" + header + "'; expected '" +
                       particle_csv_header + "'.");
    ParticleArrays staged;
    const unsigned int first_id = p.size();
    while (std::getline(in, line))
      {
        ++line_number;
        const std::string t = internal::trim(line);
        if (t.empty() || t[0] == '#')
          continue;
        const auto fields = internal::split_csv(t);
        const std::string where = file_name + ":" + std::to_string(line_number);
        if (fields.size() != 11)
          throw InputError(where + ": " + std::to_string(fields.size()) +
                           " fields, expected 11 (" + particle_csv_header +
                           ").");
        double v[10];
        for (unsigned int c = 0; c < 10; ++c)
          {
            char *end = nullptr;
            v[c] = std::strtod(fields[c].c_str(), &end);
            if (fields[c].empty() || *end != '\0' || !std::isfinite(v[c]))
              throw InputError(where + ": column " + std::to_string(c + 1) +
                               " = '" + fields[c] +
                               "' is not a finite number.");
          }
        if (v[9] <= 0.0)
          throw InputError(where + ": radius = " + fields[9] +
                           " [m] is outside the allowed range (0, inf).");
        const unsigned int type =
          materials.index_of(fields[10], where + ": material");
        staged.add(first_id + staged.size(), v[0], v[1], v[2], v[9],
                   materials.material(type).density,
                   static_cast<std::uint16_t>(type));
        const unsigned int i = staged.size() - 1;
        staged.vx[i] = v[3];
        staged.vy[i] = v[4];
        staged.vz[i] = v[5];
        staged.wx[i] = v[6];
        staged.wy[i] = v[7];
        staged.wz[i] = v[8];
      }
    if (staged.size() == 0)
      throw InputError(file_name + ": no particle rows after the header.");
    for (unsigned int i = 0; i < staged.size(); ++i)
      {
        p.add(staged.id[i], staged.x[i], staged.y[i], staged.z[i],
              staged.radius[i], materials.material(staged.type[i]).density,
              staged.type[i]);
        const unsigned int k = p.size() - 1;
        p.vx[k] = staged.vx[i];
        p.vy[k] = staged.vy[i];
        p.vz[k] = staged.vz[i];
        p.wx[k] = staged.wx[i];
        p.wy[k] = staged.wy[i];
        p.wz[k] = staged.wz[i];
      }
  }

  void write_particle_csv(const std::string &file_name,
                          const MaterialTable &materials,
                          const ParticleArrays &p)
  {
    std::vector<unsigned int> order(p.n_local);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](unsigned int a, unsigned int b) { return p.id[a] < p.id[b]; });
    const std::string temporary = file_name + ".tmp";
    {
      std::ofstream out(temporary);
      if (!out)
        throw InputError("cannot write '" + temporary + "'.");
      out << "# particle state; SI units: x,y,z [m], v [m/s], w [rad/s], "
             "radius [m]\n";
      out << particle_csv_header << '\n';
      out.precision(17);
      for (const unsigned int i : order)
        out << p.x[i] << ',' << p.y[i] << ',' << p.z[i] << ',' << p.vx[i]
            << ',' << p.vy[i] << ',' << p.vz[i] << ',' << p.wx[i] << ','
            << p.wy[i] << ',' << p.wz[i] << ',' << p.radius[i] << ','
            << materials.material(p.type[i]).name << '\n';
    }
    std::rename(temporary.c_str(), file_name.c_str());
  }
} // namespace torshear::dem
