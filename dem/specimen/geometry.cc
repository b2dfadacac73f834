#include "dem/specimen/geometry.h"

#include "common/errors.h"

#include <algorithm>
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
          const unsigned int n =
            std::max(1u, static_cast<unsigned int>(
                           std::floor(2.0 * M_PI * rho / spacing)));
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
          << " m, between rings " << rows << " m; need >= " << d
          << " and >= " << 0.5 * std::sqrt(3.0) * d
          << " m). Lower the diameter or the "
             "counts.";
        throw InputError(m.str());
      }
    MembraneLayout out;
    for (unsigned int j = 0; j < n_rings; ++j)
      for (unsigned int i = 0; i < n_per_ring; ++i)
        {
          const double phi = 2.0 * M_PI * (i + 0.5 * (j % 2)) / n_per_ring;
          out.centres.push_back({{radius * std::cos(phi),
                                  radius * std::sin(phi), (j + 0.5) * rows}});
        }
    out.tributary_area = 2.0 * M_PI * radius * height / (n_rings * n_per_ring);
    return out;
  }

  std::vector<double> wrap_membrane(Centres &m, const double r,
                                    const Centres &other,
                                    const std::vector<double> &radii,
                                    const double max_inward)
  {
    // bin the other spheres by height so that each membrane sphere tests
    // only those that can reach its height
    double r_max = 0.0, z_lo = 1e300, z_hi = -1e300;
    for (std::size_t b = 0; b < other.size(); ++b)
      {
        r_max = std::max(r_max, radii[b]);
        z_lo = std::min(z_lo, other[b][2]);
        z_hi = std::max(z_hi, other[b][2]);
      }
    const double bin = r + r_max;
    const std::size_t n_bins =
      other.empty() ? 1 : static_cast<std::size_t>((z_hi - z_lo) / bin) + 1;
    std::vector<std::vector<std::size_t>> bins(n_bins);
    for (std::size_t b = 0; b < other.size(); ++b)
      bins[static_cast<std::size_t>((other[b][2] - z_lo) / bin)].push_back(b);
    std::vector<double> moved(m.size(), 0.0);
    for (std::size_t k = 0; k < m.size(); ++k)
      {
        const double rho0 = std::hypot(m[k][0], m[k][1]);
        if (rho0 == 0.0)
          continue;
        const double ux = m[k][0] / rho0, uy = m[k][1] / rho0, z = m[k][2];
        double rho = rho0 - max_inward; // the deepest allowed
        const long c = other.empty() ? -2 : static_cast<long>((z - z_lo) / bin);
        for (long q = c - 1; q <= c + 1; ++q)
          {
            if (q < 0 || q >= static_cast<long>(n_bins))
              continue;
            for (const auto b : bins[q])
              {
                // eq. (8): |rho u + (0,0,z) - x_b| = r + r_b, the outer root
                const double d = r + radii[b], dz = z - other[b][2];
                const double proj = ux * other[b][0] + uy * other[b][1];
                const double perp2 = other[b][0] * other[b][0] +
                                     other[b][1] * other[b][1] - proj * proj;
                const double disc = d * d - dz * dz - perp2;
                if (disc <= 0.0)
                  continue;
                rho = std::max(rho, proj + std::sqrt(disc));
              }
          }
        rho = std::min(rho, rho0); // never outwards
        moved[k] = rho0 - rho;
        m[k][0] = rho * ux;
        m[k][1] = rho * uy;
      }
    return moved;
  }
} // namespace torshear::dem
