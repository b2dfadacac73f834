#include "dem/motion_group.h"

#include "dem/particle_arrays.h"

#include <cmath>

namespace torshear::dem
{
  double MotionGroup::angle(const double time) const
  {
    return amplitude * std::sin(2.0 * M_PI * frequency * time) +
           angular_rate * time;
  }

  double MotionGroup::angle_rate(const double time) const
  {
    return amplitude * 2.0 * M_PI * frequency *
             std::cos(2.0 * M_PI * frequency * time) +
           angular_rate;
  }

  void MotionGroup::capture(const ParticleArrays &p,
                            const std::uint16_t group_index)
  {
    member_ids.clear();
    x_ref.clear();
    y_ref.clear();
    z_ref.clear();
    for (unsigned int i = 0; i < p.n_local; ++i)
      if (p.group[i] == group_index)
        {
          member_ids.push_back(p.id[i]);
          x_ref.push_back(p.x[i]);
          y_ref.push_back(p.y[i]);
          z_ref.push_back(p.z[i]);
        }
  }

  void MotionGroup::impose(ParticleArrays &p,
                           const std::vector<unsigned int> &index_of_id,
                           const double time, const double dt) const
  {
    const double theta = angle(time);
    const double rate = angle_rate(time);
    const double c = std::cos(theta), s = std::sin(theta);
    for (std::size_t m = 0; m < member_ids.size(); ++m)
      {
        const unsigned int i = index_of_id[member_ids[m]];
        switch (kind)
          {
            case Kind::fixed:
              p.vx[i] = p.vy[i] = p.vz[i] = 0.0;
              p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
              break;
            case Kind::velocity:
              p.vx[i] = vx;
              p.vy[i] = vy;
              p.vz[i] = vz;
              p.x[i] += vx * dt;
              p.y[i] += vy * dt;
              p.z[i] += vz * dt;
              p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
              break;
            case Kind::rotation:
              {
                const double dx = x_ref[m] - axis_x;
                const double dy = y_ref[m] - axis_y;
                p.x[i] = axis_x + c * dx - s * dy;
                p.y[i] = axis_y + s * dx + c * dy;
                p.z[i] = z_ref[m];
                p.vx[i] = -rate * (p.y[i] - axis_y);
                p.vy[i] = rate * (p.x[i] - axis_x);
                p.vz[i] = 0.0;
                p.wx[i] = p.wy[i] = 0.0;
                p.wz[i] = rate;
                break;
              }
          }
      }
  }
} // namespace torshear::dem
