#include "dem/particle_arrays.h"

#include <algorithm>
#include <cmath>

namespace torshear::dem
{
  namespace internal
  {
    template <class T>
    void permute(std::vector<T> &v, const std::vector<unsigned int> &order,
                 std::vector<T> &scratch)
    {
      scratch.resize(order.size());
      for (std::size_t k = 0; k < order.size(); ++k)
        scratch[k] = v[order[k]];
      v.swap(scratch);
    }
  } // namespace internal

  void ParticleArrays::add(const std::uint64_t global_id, const double px,
                           const double py, const double pz,
                           const double particle_radius, const double density,
                           const std::uint16_t material)
  {
    const double m = (4.0 / 3.0) * M_PI * particle_radius * particle_radius *
                     particle_radius * density;
    id.push_back(global_id);
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    for (auto *v : {&vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz})
      v->push_back(0.0);
    radius.push_back(particle_radius);
    mass.push_back(m);
    inertia.push_back((2.0 / 5.0) * m * particle_radius * particle_radius);
    inv_mass.push_back(1.0 / m);
    inv_inertia.push_back(1.0 / inertia.back());
    type.push_back(material);
    group.push_back(0);
    n_local = size();
  }

  void ParticleArrays::clear_forces()
  {
    std::fill(fx.begin(), fx.end(), 0.0);
    std::fill(fy.begin(), fy.end(), 0.0);
    std::fill(fz.begin(), fz.end(), 0.0);
    std::fill(tx.begin(), tx.end(), 0.0);
    std::fill(ty.begin(), ty.end(), 0.0);
    std::fill(tz.begin(), tz.end(), 0.0);
  }

  void ParticleArrays::reorder(const std::vector<unsigned int> &order)
  {
    std::vector<double> scratch;
    for (auto *v : {&x,  &y,      &z,    &vx,      &vy,       &vz,         &wx,
                    &wy, &wz,     &fx,   &fy,      &fz,       &tx,         &ty,
                    &tz, &radius, &mass, &inertia, &inv_mass, &inv_inertia})
      internal::permute(*v, order, scratch);
    std::vector<std::uint64_t> scratch_id;
    internal::permute(id, order, scratch_id);
    std::vector<std::uint16_t> scratch_small;
    internal::permute(type, order, scratch_small);
    internal::permute(group, order, scratch_small);
  }

  void ParticleArrays::clear()
  {
    for (auto *v : {&x,  &y,      &z,    &vx,      &vy,       &vz,         &wx,
                    &wy, &wz,     &fx,   &fy,      &fz,       &tx,         &ty,
                    &tz, &radius, &mass, &inertia, &inv_mass, &inv_inertia})
      v->clear();
    id.clear();
    type.clear();
    group.clear();
    n_local = 0;
  }
} // namespace torshear::dem
