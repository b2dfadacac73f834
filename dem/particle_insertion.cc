#include "dem/particle_insertion.h"

#include "common/errors.h"
#include "dem/particle_arrays.h"
#include "dem/particle_grading.h"

#include <algorithm>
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
    // radii: from the grading (largest first, which packs best for random
    // sequential addition) or uniform in [radius min, radius max]
    std::vector<double> radii;
    unsigned int n_wanted = spec.n_particles;
    double r_max = spec.radius_max;
    if (!spec.grading.empty())
      {
        const auto g =
          parse_grading(spec.grading, "dem/particles/insertion/grading");
        if (spec.target_void_ratio > 0.0)
          {
            const double r_region =
              spec.region == InsertionRegion::cylinder ?
                spec.cylinder_radius :
                0.5 * std::min(spec.box_max[0] - spec.box_min[0],
                               spec.box_max[1] - spec.box_min[1]);
            const double area = spec.region == InsertionRegion::cylinder ?
                                  M_PI * r_region * r_region :
                                  (spec.box_max[0] - spec.box_min[0]) *
                                    (spec.box_max[1] - spec.box_min[1]);
            n_wanted =
              count_for_void_ratio(g, spec.target_void_ratio,
                                   area * spec.target_height,
                                   "dem/particles/insertion/target void ratio");
          }
        for (const double d : draw_diameters(g, n_wanted, spec.seed))
          radii.push_back(0.5 * d);
        std::sort(radii.rbegin(), radii.rend());
        r_max = radii.front();
      }
    const double cell = 2.0 * r_max;
    std::unordered_map<long long, std::vector<unsigned int>> bins;
    auto key = [&](long long ix, long long iy, long long iz) {
      return (ix * 1000003LL + iy) * 1000033LL + iz;
    };
    std::vector<double> xs, ys, zs, rs;
    const unsigned long long max_attempts = 200ULL * n_wanted + 100000ULL;
    unsigned long long attempts = 0;
    while (xs.size() < n_wanted && attempts < max_attempts)
      {
        ++attempts;
        const double r = radii.empty() ? spec.radius_min +
                                           (spec.radius_max - spec.radius_min) *
                                             uniform01(state) :
                                         radii[xs.size()];
        double x, y, z;
        if (spec.region == InsertionRegion::box)
          {
            x =
              spec.box_min[0] + r +
              (spec.box_max[0] - spec.box_min[0] - 2.0 * r) * uniform01(state);
            y =
              spec.box_min[1] + r +
              (spec.box_max[1] - spec.box_min[1] - 2.0 * r) * uniform01(state);
            z =
              spec.box_min[2] + r +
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
                    const double dx = x - xs[k], dy = y - ys[k], dz = z - zs[k];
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
    if (xs.size() < n_wanted)
      throw InputError("'dem/particles/insertion/number of particles' = " +
                       std::to_string(n_wanted) +
                       " [-] does not fit in the insertion region: only " +
                       std::to_string(xs.size()) +
                       " non-overlapping spheres were placed in " +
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
