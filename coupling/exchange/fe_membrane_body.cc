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
    n_contacts_ = contact_.add_forces(s, membrane_.position(), f);
    // the contacts' impulse at once, in step with the spheres'
    membrane_.kick_with(f, dt);
  }

  void FeMembraneBody::check_step(const double h) const
  {
    const double stable = membrane_.stable_time_step();
    const double s = contact_.largest_stiffness();
    const double contact =
      s > 0.0 ? 2.0 * std::sqrt(membrane_.min_mass() / s) : 1e300;
    if (h <= stable && h <= 0.5 * contact)
      return;
    std::ostringstream m;
    m << "the FE membrane's step " << h << " s ('substeps' " << substeps_
      << " x the DEM step) exceeds its stable step " << stable
      << " s or half the period limit 2 sqrt(m/S) = " << contact
      << " s of its stiffest contact (S = " << s << " N/m on a node of "
      << membrane_.min_mass()
      << " kg): lower 'substeps', or refine the membrane less.";
    throw PhysicsError(m.str());
  }

  void FeMembraneBody::second_half(const double dt)
  {
    if (++step_in_cycle_ < substeps_)
      return;
    const double h = substeps_ * dt;
    check_step(h);
    // the internal and pressure forces (external_force() stays zero: the
    // contacts have kicked the nodes at every DEM step)
    membrane_.evaluate_forces();
    membrane_.kick(h);
    step_in_cycle_ = 0;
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
