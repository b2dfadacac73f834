#include "dem/specimen/measurement.h"

#include "dem/particle_arrays.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace torshear::dem
{
  std::vector<MeasurementBox>
  slice_strips(const double radius, const double thickness, const double z_min,
               const double z_max, const unsigned int n)
  {
    std::vector<MeasurementBox> out;
    for (unsigned int k = 0; k < n; ++k)
      out.push_back(
        {{{-radius, -0.5 * thickness, z_min + (z_max - z_min) * k / n}},
         {{radius, 0.5 * thickness, z_min + (z_max - z_min) * (k + 1) / n}}});
    return out;
  }

  std::array<double, 9> local_stress(const ParticleArrays &p,
                                     const std::vector<ContactRecord> &c,
                                     const MeasurementBox &box)
  {
    return local_stress(
      p, c, [&](double x, double y, double z) { return box.contains(x, y, z); },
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

  namespace
  {
    /** The weighted mean of the members' angles and heights, those whose
     * angle is within `cut` of `centre` (every member for cut < 0). */
    void strip_mean(const std::vector<std::array<double, 3>> &m,
                    const double centre, const double cut, double &twist,
                    double &z, unsigned int &n)
    {
      double tw = 0.0, zw = 0.0, w = 0.0;
      n = 0;
      for (const auto &a : m)
        if (cut < 0.0 || std::abs(a[0] - centre) <= cut)
          {
            tw += a[2] * a[0];
            zw += a[2] * a[1];
            w += a[2];
            ++n;
          }
      twist = w > 0.0 ? tw / w : 0.0;
      z = w > 0.0 ? zw / w : 0.0;
    }

    /** The median of v (reordered). */
    double median(std::vector<double> &v)
    {
      const auto mid = v.begin() + v.size() / 2;
      std::nth_element(v.begin(), mid, v.end());
      double m = *mid;
      if (v.size() % 2 == 0)
        m = 0.5 * (m + *std::max_element(v.begin(), mid));
      return m;
    }
  } // namespace

  StripTwist strip_twist(const ParticleArrays &p,
                         const std::vector<double> &x_ref,
                         const std::vector<double> &y_ref, const double z_min,
                         const double z_max, const unsigned int n,
                         const double r_min, const int type,
                         const std::vector<double> &z_ref,
                         const double outlier_cut)
  {
    const bool lagrangian = !z_ref.empty();
    // per strip its grains' (angle, height, weight)
    std::vector<std::vector<std::array<double, 3>>> members(n);
    for (unsigned int i = 0; i < p.n_local; ++i)
      {
        const double zk = lagrangian ? z_ref[p.id[i]] : p.z[i];
        if (zk < z_min || zk >= z_max || (type >= 0 && p.type[i] != type))
          continue;
        const double xr = x_ref[p.id[i]], yr = y_ref[p.id[i]];
        if (std::hypot(xr, yr) < r_min ||
            (!lagrangian && std::hypot(p.x[i], p.y[i]) < r_min))
          continue;
        const unsigned int k =
          std::min(n - 1, static_cast<unsigned int>((zk - z_min) /
                                                    (z_max - z_min) * n));
        const double angle =
          std::atan2(xr * p.y[i] - yr * p.x[i], xr * p.x[i] + yr * p.y[i]);
        // least-squares rigid rotation of the strip: a particle's angle
        // weighs with the square of its radius (its arc length per radian)
        members[k].push_back({{angle, p.z[i], xr * xr + yr * yr}});
      }
    StripTwist t;
    t.z.assign(n, 0.0);
    t.twist.assign(n, 0.0);
    t.twist_all.assign(n, 0.0);
    t.n_particles.assign(n, 0);
    t.n_cut.assign(n, 0);
    std::vector<double> angles;
    for (unsigned int k = 0; k < n; ++k)
      {
        const auto &m = members[k];
        double z_all = 0.0;
        unsigned int n_all = 0;
        strip_mean(m, 0.0, -1.0, t.twist_all[k], z_all, n_all);
        t.twist[k] = t.twist_all[k];
        t.z[k] = z_all;
        t.n_particles[k] = n_all;
        if (outlier_cut <= 0.0 || m.size() < 3)
          continue;
        angles.resize(m.size());
        for (std::size_t j = 0; j < m.size(); ++j)
          angles[j] = m[j][0];
        const double centre = median(angles);
        for (auto &a : angles)
          a = std::abs(a - centre);
        const double cut = outlier_cut * 1.4826 * median(angles);
        strip_mean(m, centre, cut, t.twist[k], t.z[k], t.n_particles[k]);
        t.n_cut[k] = n_all - t.n_particles[k];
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
