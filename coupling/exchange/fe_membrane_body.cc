// The FE membrane in step with the DEM (multi-rate leapfrog).
#include "coupling/exchange/fe_membrane_body.h"

#include "common/errors.h"

#include <cmath>
#include <sstream>

namespace torshear::coupling
{
  FeMembraneBody::FeMembraneBody(fem::ExplicitMembrane membrane,
                                 const double contact_modulus,
                                 const double skin, const double restitution,
                                 const unsigned int substeps)
    : membrane_(std::move(membrane))
    , contact_(membrane_.kernel(), contact_modulus, skin, restitution)
    , substeps_(substeps)
  {
    contact_.set_membrane_velocity(&membrane_.velocity());
    contact_.set_membrane_mass(&membrane_.mass());
    contact_force_.assign(membrane_.kernel().n_nodes);
  }

  void FeMembraneBody::first_half(const double time, const double dt)
  {
    if (cap_motion_)
      membrane_.set_ring_motion(1, cap_motion_(time));
    membrane_.drift(dt);
  }

  void FeMembraneBody::add_forces(dem::ParticleArrays &p, const double dt)
  {
    SphereView s;
    s.n = p.n_local;
    s.x = p.x.data();
    s.y = p.y.data();
    s.z = p.z.data();
    s.radius = p.radius.data();
    s.vx = p.vx.data();
    s.vy = p.vy.data();
    s.vz = p.vz.data();
    s.mass = p.mass.data();
    s.fx = p.fx.data();
    s.fy = p.fy.data();
    s.fz = p.fz.data();
    auto &f = contact_force_;
    f.assign(membrane_.kernel().n_nodes);
    const double before = react_group_ >= 0 ? group_fz(p) : 0.0;
    const double before_mz = react_group_ >= 0 ? group_mz(p) : 0.0;
    n_contacts_ = contact_.add_forces(s, membrane_.position(), f);
    // the contacts' impulse at once, in step with the spheres'
    membrane_.kick_with(f, dt);
    if (react_group_ >= 0)
      {
        const double contacts_fz = group_fz(p) - before;
        const double contacts_mz = group_mz(p) - before_mz;
        const auto seal = react_on_cap(p);
        group_axial_force_ = contacts_fz + seal[0];
        group_torque_ = contacts_mz + seal[1];
      }
  }

  double FeMembraneBody::group_fz(const dem::ParticleArrays &p) const
  {
    double sum = 0.0;
    for (unsigned int i = 0; i < p.n_local; ++i)
      if (p.group[i] == react_group_)
        sum += p.fz[i];
    return sum;
  }

  double FeMembraneBody::group_mz(const dem::ParticleArrays &p) const
  {
    double sum = 0.0;
    for (unsigned int i = 0; i < p.n_local; ++i)
      if (p.group[i] == react_group_)
        sum += p.x[i] * p.fy[i] - p.y[i] * p.fx[i];
    return sum;
  }

  double FeMembraneBody::torque_on_group(const std::uint16_t group) const
  {
    return react_group_ >= 0 && group == react_group_ ? group_torque_ : 0.0;
  }

  double FeMembraneBody::axial_force_on_group(const std::uint16_t group) const
  {
    return react_group_ >= 0 && group == react_group_ ? group_axial_force_ :
                                                        0.0;
  }

  std::array<double, 2>
  FeMembraneBody::react_on_cap(dem::ParticleArrays &p) const
  {
    // what the membrane does to the cap: minus what ring 1 does to it; the
    // torque as hoop forces a r_i / sum r^2 (their moments sum to it)
    const double fz = -ring_axial_force(1), torque = -ring_torque(1);
    double sum_r2 = 0.0;
    unsigned int n = 0;
    for (unsigned int i = 0; i < p.n_local; ++i)
      if (p.group[i] == react_group_)
        {
          sum_r2 += p.x[i] * p.x[i] + p.y[i] * p.y[i];
          ++n;
        }
    if (n == 0)
      return {{0.0, 0.0}};
    const double a = sum_r2 > 0.0 ? torque / sum_r2 : 0.0;
    for (unsigned int i = 0; i < p.n_local; ++i)
      if (p.group[i] == react_group_)
        {
          p.fx[i] -= a * p.y[i];
          p.fy[i] += a * p.x[i];
          p.fz[i] += fz / n;
        }
    return {{fz, torque}};
  }

  void FeMembraneBody::enable_snapshots(const dealii::Triangulation<2, 3> &mesh)
  {
    mesh_ = std::make_shared<dealii::Triangulation<2, 3>>();
    mesh_->copy_triangulation(mesh);
  }

  void FeMembraneBody::write_snapshot(const std::string &directory,
                                      const unsigned int index,
                                      const double time)
  {
    if (!mesh_)
      return;
    if (!output_ || output_directory_ != directory)
      {
        output_ = std::make_shared<fem::MembraneOutput>(*mesh_, directory);
        output_directory_ = directory;
      }
    output_->write(membrane_, time, index);
  }

  std::vector<double> FeMembraneBody::state() const
  {
    const auto &x = membrane_.position();
    const auto &v = membrane_.velocity();
    const auto &f = membrane_.force();
    std::vector<double> s{double(step_in_cycle_), double(substeps_)};
    for (const auto *a : {&x.x, &x.y, &x.z, &v.x, &v.y, &v.z, &f.x, &f.y, &f.z})
      s.insert(s.end(), a->begin(), a->end());
    // the reactions on the cap of the last evaluation, which a resumed
    // run reports until its next one (older checkpoints lack them)
    s.push_back(group_axial_force_);
    s.push_back(group_torque_);
    return s;
  }

  void FeMembraneBody::set_state(const std::vector<double> &s)
  {
    const std::size_t n = membrane_.kernel().n_nodes;
    const bool reactions = s.size() == 4 + 9 * n;
    if ((s.size() != 2 + 9 * n && !reactions) ||
        !(s[1] >= 1.0 && s[1] <= 1e5) || !(s[0] >= 0.0 && s[0] < s[1]))
      throw InputError("the FE membrane's state in the checkpoint has " +
                       std::to_string(s.size()) + " numbers, this membrane " +
                       std::to_string(4 + 9 * n) + " (" + std::to_string(n) +
                       " nodes), or a cycle of DEM steps outside [1, 1e5] "
                       "or a step in it outside the cycle: not the same "
                       "membrane ('specimen/phase 3/fe membrane').");
    fem::NodalVectors x, v, f;
    std::size_t at = 2;
    for (auto *a : {&x.x, &x.y, &x.z, &v.x, &v.y, &v.z, &f.x, &f.y, &f.z})
      {
        a->assign(s.begin() + at, s.begin() + at + n);
        at += n;
      }
    membrane_.restore(x, v, f);
    group_axial_force_ = reactions ? s[2 + 9 * n] : 0.0;
    group_torque_ = reactions ? s[3 + 9 * n] : 0.0;
    step_in_cycle_ = static_cast<unsigned int>(s[0]);
    substeps_ = static_cast<unsigned int>(s[1]);
    contact_.invalidate();
  }

  double FeMembraneBody::step_limit() const
  {
    const double s = contact_.largest_stiffness();
    const double contact =
      s > 0.0 ? 2.0 * std::sqrt(membrane_.min_mass() / s) : 1e300;
    return std::min(membrane_.current_stable_time_step(), 0.5 * contact);
  }

  void FeMembraneBody::check_step(const double h, const double factor,
                                  const double limit) const
  {
    if (h <= factor * limit)
      return;
    const double s = contact_.largest_stiffness();
    std::ostringstream m;
    m << "the FE membrane's step " << h << " s ('substeps' " << substeps_
      << " x the DEM step) exceeds " << factor << " x its stable step "
      << membrane_.stable_time_step()
      << " s or half the period limit 2 sqrt(m/S) = "
      << (s > 0.0 ? 2.0 * std::sqrt(membrane_.min_mass() / s) : 1e300)
      << " s of its stiffest contact (S = " << s << " N/m on a node of "
      << membrane_.min_mass()
      << " kg): lower 'substeps' (0: adaptive), or refine the membrane "
         "less.";
    throw PhysicsError(m.str());
  }

  void FeMembraneBody::second_half(const double dt)
  {
    if (++step_in_cycle_ < substeps_)
      return;
    const double h = substeps_ * dt;
    const double limit = step_limit();
    check_step(h, adaptive_ ? 2.0 : 1.0, limit);
    // the internal and pressure forces (external_force() stays zero: the
    // contacts have kicked the nodes at every DEM step)
    membrane_.evaluate_forces();
    membrane_.kick(h);
    step_in_cycle_ = 0;
    if (adaptive_)
      substeps_ = std::max(1u, static_cast<unsigned int>(
                                 std::floor(0.8 * step_limit() / dt)));
  }

  double FeMembraneBody::ring_axial_force(const unsigned int ring) const
  {
    double f = membrane_.ring_axial_force(ring);
    for (unsigned int n = 0; n < contact_force_.z.size(); ++n)
      if (membrane_.hold_of(n) != fem::NodeHold::free &&
          membrane_.ring_of(n) == ring)
        f -= contact_force_.z[n];
    return f;
  }

  double FeMembraneBody::ring_torque(const unsigned int ring) const
  {
    double t = membrane_.ring_torque(ring);
    const auto &x = membrane_.position();
    for (unsigned int n = 0; n < contact_force_.z.size(); ++n)
      if (membrane_.hold_of(n) == fem::NodeHold::sealed &&
          membrane_.ring_of(n) == ring)
        t -= x.x[n] * contact_force_.y[n] - x.y[n] * contact_force_.x[n];
    return t;
  }

  std::string FeMembraneBody::summary() const
  {
    std::ostringstream m;
    m.precision(4);
    m << "FE membrane: " << n_contacts_ << " grain contacts, largest overlap "
      << contact_.largest_overlap() << " m, stiffest "
      << contact_.largest_stiffness() << " N/m; a membrane step every "
      << substeps_ << " DEM steps; seal forces on the membrane along z: base "
      << ring_axial_force(0) << " N, cap " << ring_axial_force(1)
      << " N; torque about z: base " << ring_torque(0) << " N m, cap "
      << ring_torque(1) << " N m";
    return m.str();
  }

  double FeMembraneBody::stored_energy() const
  {
    return membrane_.kinetic_energy() +
           fem::strain_energy(membrane_.kernel(), membrane_.material(),
                              membrane_.position()) +
           contact_.elastic_energy() +
           membrane_.pressure() *
             fem::enclosed_volume(membrane_.kernel(), membrane_.position());
  }
} // namespace torshear::coupling
