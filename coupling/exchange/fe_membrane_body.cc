// The FE membrane in step with the DEM.
#include "coupling/exchange/fe_membrane_body.h"

namespace torshear::coupling
{
  FeMembraneBody::FeMembraneBody(fem::ExplicitMembrane membrane,
                                 const double contact_modulus,
                                 const double skin, const double restitution)
    : membrane_(std::move(membrane))
    , contact_(membrane_.kernel(), contact_modulus, skin, restitution)
  {
    contact_.set_membrane_velocity(&membrane_.velocity());
  }

  void FeMembraneBody::first_half(const double time, const double dt)
  {
    if (cap_motion_)
      membrane_.set_ring_motion(1, cap_motion_(time));
    membrane_.first_half(dt);
  }

  void FeMembraneBody::add_forces(dem::ParticleArrays &p, double)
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
    auto &f = membrane_.external_force();
    f.assign(membrane_.kernel().n_nodes);
    n_contacts_ = contact_.add_forces(s, membrane_.position(), f);
    membrane_.evaluate_forces();
  }

  void FeMembraneBody::second_half(const double dt)
  {
    membrane_.second_half(dt);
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
