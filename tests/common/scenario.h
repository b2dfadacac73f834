#ifndef TORSHEAR_TESTS_COMMON_SCENARIO_H
#define TORSHEAR_TESTS_COMMON_SCENARIO_H

#include "dem/dem_parameters.h"
#include "dem/particle_arrays.h"

namespace torshear::test_support
{
  /** @brief Glass-like material with the given restitution and friction. */
  inline dem::Material glass(const double restitution, const double friction,
                             const double rolling_friction = 0.0)
  {
    dem::Material m;
    m.name = "glass";
    m.young_modulus = 63.0e9;
    m.poisson_ratio = 0.256;
    m.density = 2500.0;
    m.restitution = restitution;
    m.friction = friction;
    m.rolling_friction = rolling_friction;
    return m;
  }

  /** @brief Parameters of a programmatic scenario: one material, no walls. */
  inline dem::DemParameters scenario(const dem::Material &m)
  {
    dem::DemParameters p;
    p.materials = {m};
    p.insertion.material = m.name;
    p.gravity = {{0.0, 0.0, 0.0}};
    p.n_threads = 1;
    return p;
  }

  /** @brief Adds a plane wall of material 0 through `point` with `normal`. */
  inline void add_plane(dem::DemParameters &p, const double px, const double py,
                        const double pz, const double nx, const double ny,
                        const double nz)
  {
    dem::DemParameters::PlaneSpec s;
    s.wall.px = px;
    s.wall.py = py;
    s.wall.pz = pz;
    s.wall.nx = nx;
    s.wall.ny = ny;
    s.wall.nz = nz;
    s.material = p.materials[0].name;
    p.planes.push_back(s);
  }
} // namespace torshear::test_support

#endif
