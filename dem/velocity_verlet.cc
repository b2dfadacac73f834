#include "dem/velocity_verlet.h"

#include "dem/particle_arrays.h"

namespace torshear::dem
{
  namespace internal
  {
    /** eqs. (1), (2), (4): half kick of the free particles; eq. (3) if drift. */
    void kick(ParticleArrays &p, const double dt, const unsigned int n_threads,
              const std::vector<std::uint8_t> &prescribed, const bool drift)
    {
      const unsigned int n = p.n_local;
      const double h = 0.5 * dt;
#pragma omp parallel for num_threads(n_threads) schedule(static)
      for (unsigned int i = 0; i < n; ++i)
        {
          if (prescribed[p.group[i]])
            continue;
          const double inv_m = p.inv_mass[i];
          const double inv_i = p.inv_inertia[i];
          p.vx[i] += h * p.fx[i] * inv_m;
          p.vy[i] += h * p.fy[i] * inv_m;
          p.vz[i] += h * p.fz[i] * inv_m;
          p.wx[i] += h * p.tx[i] * inv_i;
          p.wy[i] += h * p.ty[i] * inv_i;
          p.wz[i] += h * p.tz[i] * inv_i;
          if (drift)
            {
              p.x[i] += dt * p.vx[i];
              p.y[i] += dt * p.vy[i];
              p.z[i] += dt * p.vz[i];
            }
        }
    }
  } // namespace internal

  void VelocityVerlet::first_half(ParticleArrays &p, const double dt,
                                  const unsigned int n_threads,
                                  const std::vector<std::uint8_t> &prescribed)
  {
    internal::kick(p, dt, n_threads, prescribed, true);
  }

  void VelocityVerlet::second_half(ParticleArrays &p, const double dt,
                                   const unsigned int n_threads,
                                   const std::vector<std::uint8_t> &prescribed)
  {
    internal::kick(p, dt, n_threads, prescribed, false);
  }
} // namespace torshear::dem
