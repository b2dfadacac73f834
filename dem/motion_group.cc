#include "dem/motion_group.h"

#include "dem/particle_arrays.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace torshear::dem
{
  namespace
  {
    /** Segment of the schedule active at t, or -1 before the first. */
    long active_segment(const std::vector<std::array<double, 3>> &s,
                        const double t)
    {
      long k = -1;
      for (std::size_t j = 0; j < s.size() && s[j][0] <= t; ++j)
        k = static_cast<long>(j);
      return k;
    }
  } // namespace

  double MotionGroup::angle(const double time) const
  {
    if (!schedule.empty())
      {
        const long k = active_segment(schedule, time);
        return k < 0 ? 0.0 :
                       schedule[k][1] * std::sin(2.0 * M_PI * schedule[k][2] *
                                                 (time - schedule[k][0]));
      }
    return amplitude * std::sin(2.0 * M_PI * frequency * time) +
           angular_rate * time;
  }

  double MotionGroup::angle_rate(const double time) const
  {
    if (!schedule.empty())
      {
        const long k = active_segment(schedule, time);
        const double w = k < 0 ? 0.0 : 2.0 * M_PI * schedule[k][2];
        return k < 0 ?
                 0.0 :
                 schedule[k][1] * w * std::cos(w * (time - schedule[k][0]));
      }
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
          double scale = 1.0;
          if (kind == Kind::tethered && tether_reference_radius > 0.0)
            {
              const double h = std::hypot(p.x[i] - axis_x, p.y[i] - axis_y);
              scale = h > 0.0 ? tether_reference_radius / h : 1.0;
            }
          x_ref.push_back(axis_x + scale * (p.x[i] - axis_x));
          y_ref.push_back(axis_y + scale * (p.y[i] - axis_y));
          z_ref.push_back(p.z[i]);
        }
  }

  void MotionGroup::finish_step(const ParticleArrays &p,
                                const std::vector<unsigned int> &index_of_id,
                                const double gravity_z, const double dt,
                                const double time, const bool kick)
  {
    if (kind != Kind::rigid_body)
      return;
    double mass = body_mass, inertia = body_inertia, fz = 0.0, tz = 0.0;
    const bool sum_mass = body_mass <= 0.0, sum_inertia = body_inertia <= 0.0;
    for (std::size_t m = 0; m < member_ids.size(); ++m)
      {
        const unsigned int i = index_of_id[member_ids[m]];
        const double rx = p.x[i] - axis_x, ry = p.y[i] - axis_y;
        if (sum_mass)
          mass += p.mass[i];
        if (sum_inertia)
          inertia += p.mass[i] * (rx * rx + ry * ry) + p.inertia[i];
        fz += p.fz[i]; // contact forces and the members' weight
        tz += rx * p.fy[i] - ry * p.fx[i] + p.tz[i];
      }
    if (!sum_mass)
      fz += (body_mass -
             [&]() {
               double s = 0.0;
               for (const auto id : member_ids)
                 s += p.mass[index_of_id[id]];
               return s;
             }()) *
            gravity_z;
    // eq. (7): resultants including the applied load and torque
    const double ramp =
      force_ramp_time > 0.0 ? std::min(1.0, time / force_ramp_time) : 1.0;
    body_force = fz + ramp * applied_force;
    body_torque = tz + applied_torque;
    if (drive_stiffness > 0.0 && !rotation_free) // eq. (8a): the cap's spring
      body_torque += drive_stiffness * (angle(time) - body_angle);
    if (kick && translation_free)
      z_velocity += 0.5 * dt * body_force / mass;
    if (kick && rotation_integrated())
      body_rate += 0.5 * dt * body_torque / inertia;
    last_body_mass_ = mass;
    last_body_inertia_ = inertia;
  }

  void MotionGroup::add_forces(ParticleArrays &p,
                               const std::vector<unsigned int> &index_of_id,
                               const double dt)
  {
    if (kind != Kind::tethered)
      return;
    update_radial_directions();
    if (target_contact_force > 0.0)
      {
        // eq. (10): outward contact force on the members, relaxed towards
        // the target over servo_time
        double c = 0.0;
        for (std::size_t m = 0; m < member_ids.size(); ++m)
          {
            const unsigned int i = index_of_id[member_ids[m]];
            const double hx = x_ref[m] - axis_x, hy = y_ref[m] - axis_y;
            const double h = radial_h_[m];
            if (h > 0.0)
              c += std::max(0.0, (p.fx[i] * hx + p.fy[i] * hy) / h);
          }
        last_contact_force = c;
        const double ratio =
          target_contact_force / std::max(c, 1.0e-3 * target_contact_force);
        const double rate =
          servo_time > 0.0 ? std::min(1.0, dt / servo_time) : 1.0;
        servo_scale =
          std::clamp(servo_scale * (1.0 + rate * (ratio - 1.0)), 0.2, 5.0);
      }
    const double f_radial = radial_force * servo_scale;
    for (std::size_t m = 0; m < member_ids.size(); ++m)
      {
        const unsigned int i = index_of_id[member_ids[m]];
        // eq. (9): tether spring, drag and inward radial force
        const double ex = radial_ex_[m], ey = radial_ey_[m];
        double sx = -tether_stiffness * (p.x[i] - x_ref[m]);
        double sy = -tether_stiffness * (p.y[i] - y_ref[m]);
        if (!tether_radial)
          {
            const double sr = sx * ex + sy * ey;
            sx -= sr * ex;
            sy -= sr * ey;
          }
        double dx = -tether_damping * p.vx[i], dy = -tether_damping * p.vy[i];
        if (!tether_tangential_drag)
          {
            // minus its e_theta = (-ey, ex) component
            const double drag_t = -dx * ey + dy * ex;
            dx += drag_t * ey;
            dy -= drag_t * ex;
          }
        p.fx[i] += sx + dx - f_radial * ex;
        p.fy[i] += sy + dy - f_radial * ey;
        p.fz[i] +=
          -tether_stiffness * (p.z[i] - z_ref[m]) - tether_damping * p.vz[i];
      }
  }

  void MotionGroup::update_radial_directions()
  {
    const std::size_t n = x_ref.size();
    if (radial_h_.size() != n || radial_of_axis_x_ != axis_x ||
        radial_of_axis_y_ != axis_y)
      {
        // NaN marks every member as not computed (NaN != anything)
        for (auto *v : {&radial_h_, &radial_ex_, &radial_ey_, &radial_of_x_,
                        &radial_of_y_})
          v->assign(n, std::numeric_limits<double>::quiet_NaN());
        radial_of_axis_x_ = axis_x;
        radial_of_axis_y_ = axis_y;
      }
    for (std::size_t m = 0; m < n; ++m)
      if (!(x_ref[m] == radial_of_x_[m] && y_ref[m] == radial_of_y_[m]))
        {
          const double hx = x_ref[m] - axis_x, hy = y_ref[m] - axis_y;
          const double h = std::hypot(hx, hy);
          radial_h_[m] = h;
          radial_ex_[m] = h > 0.0 ? hx / h : 0.0;
          radial_ey_[m] = h > 0.0 ? hy / h : 0.0;
          radial_of_x_[m] = x_ref[m];
          radial_of_y_[m] = y_ref[m];
        }
  }

  void MotionGroup::impose(ParticleArrays &p,
                           const std::vector<unsigned int> &index_of_id,
                           const double time, const double dt)
  {
    if (kind == Kind::tethered)
      return;
    if (kind == Kind::rigid_body)
      {
        drift_body(time, dt);
        place_rotated(p, index_of_id, body_angle, body_rate, z_offset,
                      z_velocity);
        return;
      }
    if (kind == Kind::rotation)
      {
        place_rotated(p, index_of_id, angle(time), angle_rate(time), 0.0, 0.0);
        return;
      }
    for (std::size_t m = 0; m < member_ids.size(); ++m)
      {
        const unsigned int i = index_of_id[member_ids[m]];
        if (kind == Kind::velocity)
          {
            p.vx[i] = vx;
            p.vy[i] = vy;
            p.vz[i] = vz;
            p.x[i] += vx * dt;
            p.y[i] += vy * dt;
            p.z[i] += vz * dt;
          }
        else // fixed
          p.vx[i] = p.vy[i] = p.vz[i] = 0.0;
        p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
      }
  }

  void MotionGroup::drift_body(const double time, const double dt)
  {
    // eq. (6): first half kick (from finish_step of the last step) done;
    // drift of the body, then the members follow rigidly
    if (translation_free)
      {
        if (last_body_mass_ > 0.0)
          z_velocity += 0.5 * dt * body_force / last_body_mass_;
        z_offset += dt * z_velocity;
      }
    if (rotation_integrated())
      {
        if (last_body_inertia_ > 0.0)
          body_rate += 0.5 * dt * body_torque / last_body_inertia_;
        body_angle += dt * body_rate;
      }
    else
      {
        body_angle = angle(time);
        body_rate = angle_rate(time);
      }
  }

  void MotionGroup::place_rotated(ParticleArrays &p,
                                  const std::vector<unsigned int> &index_of_id,
                                  const double theta, const double rate,
                                  const double dz, const double vz_body) const
  {
    const double c = std::cos(theta), s = std::sin(theta);
    for (std::size_t m = 0; m < member_ids.size(); ++m)
      {
        const unsigned int i = index_of_id[member_ids[m]];
        const double dx = x_ref[m] - axis_x, dy = y_ref[m] - axis_y;
        p.x[i] = axis_x + c * dx - s * dy;
        p.y[i] = axis_y + s * dx + c * dy;
        p.z[i] = z_ref[m] + dz;
        p.vx[i] = -rate * (p.y[i] - axis_y);
        p.vy[i] = rate * (p.x[i] - axis_x);
        p.vz[i] = vz_body;
        p.wx[i] = p.wy[i] = 0.0;
        p.wz[i] = rate;
      }
  }
} // namespace torshear::dem
