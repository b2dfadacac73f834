// The membrane's explicit time stepping and its rings.
#include "fem/membrane/explicit_membrane.h"

#include "common/errors.h"
#include "fem/fem_errors.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace torshear::fem
{
  double SvkMembraneMaterial::wave_speed() const
  {
    return std::sqrt((lambda_s + 2.0 * mu) / density);
  }

  ExplicitMembrane::ExplicitMembrane(MembraneKernelData kernel,
                                     SvkMembraneMaterial material)
    : kernel_(std::move(kernel))
    , material_(material)
    , mass_(lumped_masses(kernel_, material_))
    , hold_(kernel_.n_nodes, NodeHold::free)
    , ring_(kernel_.n_nodes, 0)
  {
    position_.x = kernel_.x0;
    position_.y = kernel_.y0;
    position_.z = kernel_.z0;
    velocity_.assign(kernel_.n_nodes);
    force_.assign(kernel_.n_nodes);
    external_.assign(kernel_.n_nodes);
  }

  void ExplicitMembrane::hold(const unsigned int ring, const NodeHold how,
                              const std::function<bool(double)> &where)
  {
    for (unsigned int n = 0; n < kernel_.n_nodes; ++n)
      if (where(kernel_.z0[n]))
        {
          hold_[n] = how;
          ring_[n] = static_cast<unsigned char>(ring);
          place_held(n);
        }
  }

  void ExplicitMembrane::set_ring_motion(const unsigned int ring,
                                         const RingMotion &motion)
  {
    motion_.at(ring) = motion;
  }

  // a held node at its ring's rigid motion (sealed: all of it; axial
  // held: its height only)
  void ExplicitMembrane::restore(const NodalVectors &x, const NodalVectors &v,
                                 const NodalVectors &f)
  {
    for (const auto *a : {&x.x, &x.y, &x.z, &v.x, &v.y, &v.z, &f.x, &f.y, &f.z})
      if (a->size() != kernel_.n_nodes)
        throw InputError("a saved membrane state has " +
                         std::to_string(a->size()) + " nodes, the mesh " +
                         std::to_string(kernel_.n_nodes) +
                         ": not the same membrane.");
    position_ = x;
    velocity_ = v;
    force_ = f;
  }

  void ExplicitMembrane::place_held(const unsigned int n)
  {
    const RingMotion &m = motion_[ring_[n]];
    if (hold_[n] == NodeHold::axial_held)
      {
        position_.z[n] = kernel_.z0[n] + m.shift[2];
        velocity_.z[n] = 0.0;
        return;
      }
    const double c = std::cos(m.angle), s = std::sin(m.angle);
    position_.x[n] = c * kernel_.x0[n] - s * kernel_.y0[n] + m.shift[0];
    position_.y[n] = s * kernel_.x0[n] + c * kernel_.y0[n] + m.shift[1];
    position_.z[n] = kernel_.z0[n] + m.shift[2];
  }

  double ExplicitMembrane::stable_time_step() const
  {
    return 0.5 * kernel_.min_edge / material_.wave_speed();
  }

  double ExplicitMembrane::current_stable_time_step() const
  {
    // the edges of a cell in deal.II's lexicographic vertex order
    constexpr unsigned int edges[4][2] = {{0, 1}, {2, 3}, {0, 2}, {1, 3}};
    const auto &x = position_;
    const auto &k = kernel_;
    double worst = 1e300; // min over edges of L0 / growth of the speed
    for (const auto &cell : k.cells)
      for (const auto &e : edges)
        {
          const unsigned int a = cell[e[0]], b = cell[e[1]];
          const double l0 =
            std::hypot(k.x0[a] - k.x0[b], k.y0[a] - k.y0[b], k.z0[a] - k.z0[b]);
          const double l =
            std::hypot(x.x[a] - x.x[b], x.y[a] - x.y[b], x.z[a] - x.z[b]);
          const double lambda = l / l0;
          const double growth =
            lambda > 1.0 ? std::sqrt(0.5 * (3.0 * lambda * lambda - 1.0)) : 1.0;
          worst = std::min(worst, l0 / growth);
        }
    return 0.5 * worst / material_.wave_speed();
  }

  void ExplicitMembrane::evaluate_forces()
  {
    force_ = external_;
    add_internal_forces(kernel_, material_, position_, force_);
    if (pressure_ != 0.0)
      add_pressure_forces(kernel_, pressure_, position_, force_);
  }

  // v += h (f/m - c v), the damping taken at the midpoint of the kick
  void ExplicitMembrane::kick(const double h)
  {
    const double a = 1.0 - 0.5 * damping_ * h, b = 1.0 + 0.5 * damping_ * h;
    for (unsigned int n = 0; n < kernel_.n_nodes; ++n)
      {
        if (hold_[n] == NodeHold::sealed)
          continue;
        const double w = h / mass_[n];
        velocity_.x[n] = (a * velocity_.x[n] + w * force_.x[n]) / b;
        velocity_.y[n] = (a * velocity_.y[n] + w * force_.y[n]) / b;
        if (hold_[n] == NodeHold::free)
          velocity_.z[n] = (a * velocity_.z[n] + w * force_.z[n]) / b;
      }
  }

  // positions by dt; held nodes placed at their ring, sealed ones with the
  // ring's velocity
  void ExplicitMembrane::drift(const double dt)
  {
    for (unsigned int n = 0; n < kernel_.n_nodes; ++n)
      {
        if (hold_[n] == NodeHold::sealed)
          {
            const double x = position_.x[n], y = position_.y[n],
                         z = position_.z[n];
            place_held(n);
            velocity_.x[n] = (position_.x[n] - x) / dt;
            velocity_.y[n] = (position_.y[n] - y) / dt;
            velocity_.z[n] = (position_.z[n] - z) / dt;
            continue;
          }
        position_.x[n] += dt * velocity_.x[n];
        position_.y[n] += dt * velocity_.y[n];
        if (hold_[n] == NodeHold::axial_held)
          place_held(n);
        else
          position_.z[n] += dt * velocity_.z[n];
      }
  }

  void ExplicitMembrane::step(const double dt)
  {
    evaluate_forces();
    kick(dt);
    drift(dt);
  }

  void ExplicitMembrane::kick_with(const NodalVectors &f, const double h)
  {
    for (unsigned int n = 0; n < kernel_.n_nodes; ++n)
      {
        if (hold_[n] == NodeHold::sealed)
          continue;
        const double w = h / mass_[n];
        velocity_.x[n] += w * f.x[n];
        velocity_.y[n] += w * f.y[n];
        if (hold_[n] == NodeHold::free)
          velocity_.z[n] += w * f.z[n];
      }
  }

  double ExplicitMembrane::min_mass() const
  {
    return *std::min_element(mass_.begin(), mass_.end());
  }

  double ExplicitMembrane::free_residual() const
  {
    double largest = 0.0, internal = 0.0;
    for (unsigned int n = 0; n < kernel_.n_nodes; ++n)
      {
        const double fx = std::abs(force_.x[n]), fy = std::abs(force_.y[n]),
                     fz = std::abs(force_.z[n]);
        internal = std::max({internal, fx, fy, fz});
        if (hold_[n] == NodeHold::sealed)
          continue;
        largest = std::max({largest, fx, fy});
        if (hold_[n] == NodeHold::free)
          largest = std::max(largest, fz);
      }
    return internal > 0.0 ? largest / internal : 0.0;
  }

  double ExplicitMembrane::relax(const double dt, const double tolerance,
                                 const unsigned int max_steps)
  {
    for (unsigned int k = 0; k < max_steps; ++k)
      {
        step(dt);
        if (k > 10 && free_residual() < tolerance)
          return free_residual();
      }
    throw ConvergenceError("the membrane's dynamic relaxation did not reach "
                           "a residual of " +
                           std::to_string(tolerance) + " in " +
                           std::to_string(max_steps) + " steps (" +
                           std::to_string(free_residual()) + ").");
  }

  double ExplicitMembrane::ring_torque(const unsigned int ring) const
  {
    double t = 0.0;
    for (unsigned int n = 0; n < kernel_.n_nodes; ++n)
      if (hold_[n] == NodeHold::sealed && ring_[n] == ring)
        t -= position_.x[n] * force_.y[n] - position_.y[n] * force_.x[n];
    return t;
  }

  double ExplicitMembrane::ring_axial_force(const unsigned int ring) const
  {
    double f = 0.0;
    for (unsigned int n = 0; n < kernel_.n_nodes; ++n)
      if (hold_[n] != NodeHold::free && ring_[n] == ring)
        f -= force_.z[n];
    return f;
  }

  double ExplicitMembrane::kinetic_energy() const
  {
    double e = 0.0;
    for (unsigned int n = 0; n < kernel_.n_nodes; ++n)
      e += 0.5 * mass_[n] *
           (velocity_.x[n] * velocity_.x[n] + velocity_.y[n] * velocity_.y[n] +
            velocity_.z[n] * velocity_.z[n]);
    return e;
  }
} // namespace torshear::fem
