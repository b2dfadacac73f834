#include "dem/particle_insertion.h"

#include "common/errors.h"
#include "dem/particle_arrays.h"
#include "dem/particle_grading.h"

#include <algorithm>
#include <array>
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

  namespace
  {
    /** Radii from the grading, largest first (which packs best for random
     *  sequential addition); @p n_wanted follows a target void ratio. */
    std::vector<double> graded_radii(const DemParameters::Insertion &spec,
                                     unsigned int &n_wanted)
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
      std::vector<double> radii;
      for (const double d : draw_diameters(g, n_wanted, spec.seed))
        radii.push_back(0.5 * d);
      std::sort(radii.rbegin(), radii.rend());
      return radii;
    }

    /** A uniformly random centre of a sphere of radius @p r inside the
     *  insertion region. */
    std::array<double, 3> random_centre(const DemParameters::Insertion &spec,
                                        const double r, std::uint64_t &state)
    {
      double x, y, z;
      if (spec.region == InsertionRegion::box)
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
      return {{x, y, z}};
    }

    /** Placed spheres hashed by cell (edge = the largest diameter), for the
     *  overlap test of random sequential addition. */
    class PlacedSpheres
    {
    public:
      explicit PlacedSpheres(const double cell)
        : cell_(cell)
      {}

      bool is_free(const double x, const double y, const double z,
                   const double r) const
      {
        const auto [ix, iy, iz] = cell_of(x, y, z);
        for (long long a = -1; a <= 1; ++a)
          for (long long b = -1; b <= 1; ++b)
            for (long long c = -1; c <= 1; ++c)
              {
                const auto it = bins_.find(key(ix + a, iy + b, iz + c));
                if (it == bins_.end())
                  continue;
                for (const unsigned int k : it->second)
                  {
                    const double dx = x - xs[k], dy = y - ys[k], dz = z - zs[k];
                    const double s = r + rs[k];
                    if (dx * dx + dy * dy + dz * dz < s * s)
                      return false;
                  }
              }
        return true;
      }

      void add(const double x, const double y, const double z, const double r)
      {
        const auto [ix, iy, iz] = cell_of(x, y, z);
        bins_[key(ix, iy, iz)].push_back(static_cast<unsigned int>(xs.size()));
        xs.push_back(x);
        ys.push_back(y);
        zs.push_back(z);
        rs.push_back(r);
      }

      std::vector<double> xs, ys, zs, rs;

    private:
      std::array<long long, 3> cell_of(const double x, const double y,
                                       const double z) const
      {
        return {{static_cast<long long>(std::floor(x / cell_)),
                 static_cast<long long>(std::floor(y / cell_)),
                 static_cast<long long>(std::floor(z / cell_))}};
      }
      static long long key(long long ix, long long iy, long long iz)
      {
        return (ix * 1000003LL + iy) * 1000033LL + iz;
      }

      double cell_;
      std::unordered_map<long long, std::vector<unsigned int>> bins_;
    };
  } // namespace

  void insert_particles(const DemParameters::Insertion &spec,
                        const unsigned int material, const double density,
                        ParticleArrays &p)
  {
    std::uint64_t state = spec.seed;
    // radii: from the grading or uniform in [radius min, radius max]
    unsigned int n_wanted = spec.n_particles;
    std::vector<double> radii;
    if (!spec.grading.empty())
      radii = graded_radii(spec, n_wanted);
    const double r_max = radii.empty() ? spec.radius_max : radii.front();
    PlacedSpheres placed(2.0 * r_max);
    const unsigned long long max_attempts = 200ULL * n_wanted + 100000ULL;
    unsigned long long attempts = 0;
    while (placed.xs.size() < n_wanted && attempts < max_attempts)
      {
        ++attempts;
        const double r = radii.empty() ? spec.radius_min +
                                           (spec.radius_max - spec.radius_min) *
                                             uniform01(state) :
                                         radii[placed.xs.size()];
        const auto [x, y, z] = random_centre(spec, r, state);
        if (placed.is_free(x, y, z, r))
          placed.add(x, y, z, r);
      }
    if (placed.xs.size() < n_wanted)
      throw InputError("'dem/particles/insertion/number of particles' = " +
                       std::to_string(n_wanted) +
                       " [-] does not fit in the insertion region: only " +
                       std::to_string(placed.xs.size()) +
                       " non-overlapping spheres were placed in " +
                       std::to_string(attempts) +
                       " attempts. Enlarge the region or lower the number.");
    const unsigned int first_id = p.size();
    for (std::size_t k = 0; k < placed.xs.size(); ++k)
      {
        p.add(first_id + k, placed.xs[k], placed.ys[k], placed.zs[k],
              placed.rs[k], density, static_cast<std::uint16_t>(material));
        const unsigned int i = p.size() - 1;
        p.vx[i] = spec.velocity[0];
        p.vy[i] = spec.velocity[1];
        p.vz[i] = spec.velocity[2];
      }
  }
} // namespace torshear::dem
