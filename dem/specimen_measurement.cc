#include "dem/specimen_measurement.h"

#include "dem/particle_arrays.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace torshear::dem
{
  std::vector<MeasurementBox> slice_strips(const double radius,
                                           const double thickness,
                                           const double z_min,
                                           const double z_max,
                                           const unsigned int n)
  {
    std::vector<MeasurementBox> out;
    for (unsigned int k = 0; k < n; ++k)
      out.push_back({{{-radius, -0.5 * thickness, z_min + (z_max - z_min) * k / n}},
                     {{radius, 0.5 * thickness,
                       z_min + (z_max - z_min) * (k + 1) / n}}});
    return out;
  }

  std::array<double, 9> local_stress(const ParticleArrays &p,
                                     const std::vector<ContactRecord> &c,
                                     const MeasurementBox &box)
  {
    return local_stress(
      p, c,
      [&](double x, double y, double z) { return box.contains(x, y, z); },
      box.volume());
  }

  double overburden(const ParticleArrays &p, const double z, const double area,
                    const double gravity)
  {
    double m = 0.0;
    for (unsigned int i = 0; i < p.n_local; ++i)
      if (p.z[i] > z)
        m += p.mass[i];
    return gravity * m / area;
  }

  std::array<double, 9>
  local_stress(const ParticleArrays &p, const std::vector<ContactRecord> &c,
               const std::function<bool(double, double, double)> &contains,
               const double region_volume)
  {
    std::unordered_map<std::uint64_t, bool> inside;
    double solid = 0.0;
    for (unsigned int i = 0; i < p.n_local; ++i)
      {
        const bool in = contains(p.x[i], p.y[i], p.z[i]);
        inside[p.id[i]] = in;
        if (in)
          solid += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
      }
    std::array<double, 9> s{};
    if (solid == 0.0)
      return s;
    auto add = [&](const double ax, const double ay, const double az,
                   const double fx, const double fy, const double fz) {
      const double a[3] = {ax, ay, az}, f[3] = {fx, fy, fz};
      for (int r = 0; r < 3; ++r)
        for (int q = 0; q < 3; ++q)
          s[3 * r + q] += a[r] * f[q];
    };
    for (const auto &k : c)
      {
        if (inside[k.id_i])
          add(k.cx - k.xi, k.cy - k.yi, k.cz - k.zi, k.fx, k.fy, k.fz);
        if (inside[k.id_j])
          add(k.cx - k.xj, k.cy - k.yj, k.cz - k.zj, -k.fx, -k.fy, -k.fz);
      }
    // eq. (5): V = sum V_p / (1 - n), n = 1 - sum V_p / V_box
    const double porosity = 1.0 - solid / region_volume;
    const double volume = solid / (1.0 - porosity);
    // eq. (4): compressive contact forces give negative (tension-positive)
    // stress: the force on p points towards its centre, opposite to the arm
    for (double &v : s)
      v /= volume;
    return s;
  }

  double mean_stress(const std::array<double, 9> &s)
  {
    return -(s[0] + s[4] + s[8]) / 3.0;
  }

  double void_ratio(const ParticleArrays &p, const MeasurementBox &box)
  {
    double solid = 0.0;
    for (unsigned int i = 0; i < p.n_local; ++i)
      if (box.contains(p.x[i], p.y[i], p.z[i]))
        solid += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
    return solid > 0.0 ? box.volume() / solid - 1.0 : INFINITY;
  }

  double coordination_number(const std::vector<ContactRecord> &c,
                             const unsigned int n)
  {
    return n > 0 ? 2.0 * c.size() / n : 0.0;
  }

  StripTwist strip_twist(const ParticleArrays &p,
                         const std::vector<double> &x_ref,
                         const std::vector<double> &y_ref, const double z_min,
                         const double z_max, const unsigned int n,
                         const double r_min, const int type,
                         const std::vector<double> &z_ref)
  {
    const bool lagrangian = !z_ref.empty();
    StripTwist t;
    t.z.assign(n, 0.0);
    t.twist.assign(n, 0.0);
    t.n_particles.assign(n, 0);
    std::vector<double> weight(n, 0.0);
    for (unsigned int i = 0; i < p.n_local; ++i)
      {
        const double zk = lagrangian ? z_ref[p.id[i]] : p.z[i];
        if (zk < z_min || zk >= z_max || (type >= 0 && p.type[i] != type))
          continue;
        const double xr = x_ref[p.id[i]], yr = y_ref[p.id[i]];
        if (std::hypot(xr, yr) < r_min ||
            (!lagrangian && std::hypot(p.x[i], p.y[i]) < r_min))
          continue;
        const unsigned int k = std::min(
          n - 1, static_cast<unsigned int>((zk - z_min) / (z_max - z_min) * n));
        const double angle = std::atan2(xr * p.y[i] - yr * p.x[i],
                                        xr * p.x[i] + yr * p.y[i]);
        // least-squares rigid rotation of the strip: a particle's angle
        // weighs with the square of its radius (its arc length per radian)
        const double w = xr * xr + yr * yr;
        t.z[k] += w * p.z[i];
        t.twist[k] += w * angle;
        weight[k] += w;
        ++t.n_particles[k];
      }
    for (unsigned int k = 0; k < n; ++k)
      if (t.n_particles[k] > 0)
        {
          t.z[k] /= weight[k];
          t.twist[k] /= weight[k];
        }
    return t;
  }

  void positions_by_id(const ParticleArrays &p, std::vector<double> &x_ref,
                       std::vector<double> &y_ref, std::vector<double> &z_ref)
  {
    std::uint64_t max_id = 0;
    for (const auto id : p.id)
      max_id = std::max(max_id, id);
    x_ref.assign(max_id + 1, 0.0);
    y_ref.assign(max_id + 1, 0.0);
    z_ref.assign(max_id + 1, 0.0);
    for (unsigned int i = 0; i < p.size(); ++i)
      {
        x_ref[p.id[i]] = p.x[i];
        y_ref[p.id[i]] = p.y[i];
        z_ref[p.id[i]] = p.z[i];
      }
  }

  std::vector<double> shear_strain_profile(const StripTwist &t, const double r)
  {
    const std::size_t n = t.z.size();
    std::vector<double> g(n, 0.0);
    for (std::size_t k = 0; k < n; ++k)
      {
        const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 < n ? k + 1 : k;
        if (b > a && t.z[b] != t.z[a])
          g[k] = r * (t.twist[b] - t.twist[a]) / (t.z[b] - t.z[a]);
      }
    return g;
  }

  double band_torque(const std::vector<ContactRecord> &c,
                     const std::function<bool(std::uint64_t)> &in_band)
  {
    double t = 0.0;
    for (const auto &k : c)
      {
        const bool bi = in_band(k.id_i), bj = in_band(k.id_j);
        if (bi == bj)
          continue;
        // moment about the axis of the force on the band particle taken at
        // the contact point: x_p x f + (x_c - x_p) x f, i.e. the force part
        // plus the particle's axial contact torque
        const double sign = bi ? 1.0 : -1.0;
        t += sign * (k.cx * k.fy - k.cy * k.fx);
      }
    return t;
  }

  std::vector<double> cumulative_torque(const std::vector<ContactRecord> &c,
                                        const double z0,
                                        const std::vector<double> &radii)
  {
    std::vector<double> t(radii.size(), 0.0);
    for (const auto &k : c)
      {
        const bool i_above = k.zi >= z0, j_above = k.zj >= z0;
        if (i_above == j_above)
          continue;
        const double sign = i_above ? 1.0 : -1.0; // force on the upper one
        const double moment = sign * (k.cx * k.fy - k.cy * k.fx);
        const double rc = std::hypot(k.cx, k.cy);
        for (std::size_t m = 0; m < radii.size(); ++m)
          if (rc < radii[m])
            t[m] += moment;
      }
    return t;
  }
} // namespace torshear::dem
