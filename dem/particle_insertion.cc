#include "dem/particle_insertion.h"

#include "dem/errors.h"
#include "dem/particle_arrays.h"

#include <cmath>
#include <unordered_map>
#include <vector>

namespace torshear::dem
{
  double uniform01(std::uint64_t &state)
  {
    // splitmix64 (Steele, Lea & Flood 2014)
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }

  void insert_particles(const DemParameters::Insertion &spec,
                        const unsigned int material, const double density,
                        ParticleArrays &p)
  {
    std::uint64_t state = spec.seed;
    const double cell = 2.0 * spec.radius_max;
    std::unordered_map<long long, std::vector<unsigned int>> bins;
    auto key = [&](long long ix, long long iy, long long iz) {
      return (ix * 1000003LL + iy) * 1000033LL + iz;
    };
    std::vector<double> xs, ys, zs, rs;
    const unsigned long long max_attempts =
      200ULL * spec.n_particles + 100000ULL;
    unsigned long long attempts = 0;
    while (xs.size() < spec.n_particles && attempts < max_attempts)
      {
        ++attempts;
        const double r = spec.radius_min +
                         (spec.radius_max - spec.radius_min) * uniform01(state);
        double x, y, z;
        if (spec.region == "box")
          {
            x = spec.box_min[0] + r +
                (spec.box_max[0] - spec.box_min[0] - 2.0 * r) * uniform01(state);
            y = spec.box_min[1] + r +
                (spec.box_max[1] - spec.box_min[1] - 2.0 * r) * uniform01(state);
            z = spec.box_min[2] + r +
                (spec.box_max[2] - spec.box_min[2] - 2.0 * r) * uniform01(state);
          }
        else
          {
            const double rr = spec.cylinder_radius - r;
            const double rho = rr * std::sqrt(uniform01(state));
            const double phi = 2.0 * M_PI * uniform01(state);
            x = rho * std::cos(phi);
            y = rho * std::sin(phi);
            z = spec.cylinder_z_min + r +
                (spec.cylinder_z_max - spec.cylinder_z_min - 2.0 * r) *
                  uniform01(state);
          }
        const long long ix = static_cast<long long>(std::floor(x / cell));
        const long long iy = static_cast<long long>(std::floor(y / cell));
        const long long iz = static_cast<long long>(std::floor(z / cell));
        bool free = true;
        for (long long a = -1; a <= 1 && free; ++a)
          for (long long b = -1; b <= 1 && free; ++b)
            for (long long c = -1; c <= 1 && free; ++c)
              {
                const auto it = bins.find(key(ix + a, iy + b, iz + c));
                if (it == bins.end())
                  continue;
                for (const unsigned int k : it->second)
                  {
                    const double dx = x - xs[k], dy = y - ys[k],
                                 dz = z - zs[k];
                    const double s = r + rs[k];
                    if (dx * dx + dy * dy + dz * dz < s * s)
                      {
                        free = false;
                        break;
                      }
                  }
              }
        if (!free)
          continue;
        bins[key(ix, iy, iz)].push_back(static_cast<unsigned int>(xs.size()));
        xs.push_back(x);
        ys.push_back(y);
        zs.push_back(z);
        rs.push_back(r);
      }
    if (xs.size() < spec.n_particles)
      throw InputError(
        "'dem/particles/insertion/number of particles' = " +
        std::to_string(spec.n_particles) +
        " [-] does not fit in the insertion region: only " +
        std::to_string(xs.size()) + " non-overlapping spheres were placed in " +
        std::to_string(attempts) +
        " attempts. Enlarge the region or lower the number.");
    const unsigned int first_id = p.size();
    for (std::size_t k = 0; k < xs.size(); ++k)
      {
        p.add(first_id + k, xs[k], ys[k], zs[k], rs[k], density,
              static_cast<std::uint16_t>(material));
        const unsigned int i = p.size() - 1;
        p.vx[i] = spec.velocity[0];
        p.vy[i] = spec.velocity[1];
        p.vz[i] = spec.velocity[2];
      }
  }
} // namespace torshear::dem
