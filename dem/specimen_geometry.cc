#include "dem/specimen_geometry.h"

#include "dem/errors.h"

#include <cmath>
#include <sstream>

namespace torshear::dem
{
  Centres cap_clump(const double r_outer, const double r_inner,
                    const unsigned int n_rings, const unsigned int n_discs,
                    const double d, const double spacing, const double z_bottom)
  {
    Centres c;
    for (unsigned int k = 0; k < n_discs; ++k)
      for (unsigned int j = 0; j < n_rings; ++j)
        {
          const double rho =
            n_rings > 1 ? r_outer - (r_outer - r_inner) * j / (n_rings - 1) :
                          r_outer;
          const unsigned int n = std::max(
            1u, static_cast<unsigned int>(std::floor(2.0 * M_PI * rho / spacing)));
          for (unsigned int i = 0; i < n; ++i)
            {
              const double phi = 2.0 * M_PI * i / n;
              c.push_back({{rho * std::cos(phi), rho * std::sin(phi),
                            z_bottom + 0.5 * d + k * d}});
            }
        }
    return c;
  }

  MembraneLayout membrane(const double radius, const double height,
                          const unsigned int n_rings,
                          const unsigned int n_per_ring, const double d,
                          const std::string &path)
  {
    const double along = 2.0 * M_PI * radius / n_per_ring;
    const double rows = height / n_rings;
    if (along < d || rows < 0.5 * std::sqrt(3.0) * d)
      {
        std::ostringstream m;
        m << "'" << path << "': membrane spheres of diameter " << d
          << " m overlap their neighbours (spacing along a ring " << along
          << " m, between rings " << rows << " m; need >= " << d << " and >= "
          << 0.5 * std::sqrt(3.0) * d << " m). Lower the diameter or the "
             "counts.";
        throw InputError(m.str());
      }
    MembraneLayout out;
    for (unsigned int j = 0; j < n_rings; ++j)
      for (unsigned int i = 0; i < n_per_ring; ++i)
        {
          const double phi = 2.0 * M_PI * (i + 0.5 * (j % 2)) / n_per_ring;
          out.centres.push_back({{radius * std::cos(phi), radius * std::sin(phi),
                                  (j + 0.5) * rows}});
        }
    out.tributary_area = 2.0 * M_PI * radius * height / (n_rings * n_per_ring);
    return out;
  }
} // namespace torshear::dem
