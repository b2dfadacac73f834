#include "dem/particle_io.h"

#include "common/csv_table.h"
#include "common/errors.h"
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
  void read_particle_csv(const std::string &file_name,
                         const MaterialTable &materials, ParticleArrays &p)
  {
    if (!std::ifstream(file_name))
      throw InputError("cannot open the particle file '" + file_name + "'.");
    const CsvTable table =
      CsvTable::read(file_name, CsvTable::LineEnds::crlf_allowed);
    std::string header;
    for (const auto &f : table.columns())
      header += (header.empty() ? "" : ",") + f;
    if (header != particle_csv_header)
      throw InputError(file_name + ":" + std::to_string(table.header_line()) +
                       ": the header is '" + header + "'; expected '" +
                       particle_csv_header + "'.");
    ParticleArrays staged;
    const unsigned int first_id = p.size();
    for (std::size_t row = 0; row < table.n_rows(); ++row)
      {
        const std::string where = table.where(row);
        double v[10];
        for (unsigned int c = 0; c < 10; ++c)
          v[c] = table.finite_number(row, c);
        if (v[9] <= 0.0)
          throw InputError(where + ": radius = " + table.text(row, 9) +
                           " [m] is outside the allowed range (0, inf).");
        const unsigned int type =
          materials.index_of(table.text(row, 10), where + ": material");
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
    std::sort(order.begin(), order.end(), [&](unsigned int a, unsigned int b) {
      return p.id[a] < p.id[b];
    });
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
        out << p.x[i] << ',' << p.y[i] << ',' << p.z[i] << ',' << p.vx[i] << ','
            << p.vy[i] << ',' << p.vz[i] << ',' << p.wx[i] << ',' << p.wy[i]
            << ',' << p.wz[i] << ',' << p.radius[i] << ','
            << materials.material(p.type[i]).name << '\n';
    }
    std::rename(temporary.c_str(), file_name.c_str());
  }
} // namespace torshear::dem
