#ifndef TORSHEAR_COUPLING_EXCHANGE_FE_MEMBRANE_BODY_H
#define TORSHEAR_COUPLING_EXCHANGE_FE_MEMBRANE_BODY_H

#include "coupling/exchange/membrane_contact.h"
#include "dem/coupled_body.h"
#include "fem/membrane/explicit_membrane.h"

#include <functional>

namespace torshear::coupling
{
  /**
   * @brief The FE membrane stepped with the DEM (dem::CoupledBody;
   * docs/theory/membrane.md, "Time integration").
   *
   * Multi-rate leapfrog: the membrane's nodes drift at every DEM step with
   * their current velocities (so the spheres always meet it where it is),
   * and the contacts kick spheres and nodes at every DEM step with equal
   * and opposite impulses (momentum is exchanged exactly, without lag);
   * only the membrane's internal and pressure forces, the costly part, are
   * evaluated every `substeps` DEM steps, kicking the nodes by substeps x
   * dt. substeps = 1 is the plain leapfrog in step with the DEM.
   *
   * A membrane step longer than its stable step, or than 2 sqrt(m/S) of
   * its stiffest contact on its lightest node, stops the run with a
   * PhysicsError naming both.
   */
  class FeMembraneBody : public dem::CoupledBody
  {
  public:
    FeMembraneBody(fem::ExplicitMembrane membrane, double contact_modulus,
                   double skin, double restitution = 1.0,
                   unsigned int substeps = 1);

    /** @brief The cap ring's motion at time t (ring 1). */
    void follow_cap(std::function<fem::RingMotion(double)> cap_motion)
    {
      cap_motion_ = std::move(cap_motion);
    }

    void first_half(double time, double dt) override;
    void add_forces(dem::ParticleArrays &particles, double dt) override;
    void second_half(double dt) override;
    double stored_energy() const override;
    std::string name() const override { return "FE membrane"; }

    const fem::ExplicitMembrane &membrane() const { return membrane_; }
    fem::ExplicitMembrane &membrane() { return membrane_; }
    const MembraneContact &contact() const { return contact_; }
    unsigned int n_contacts() const { return n_contacts_; }
    /** @brief Force along z and torque about z that ring `ring` applies
     * to the membrane [N], [N m]: the held nodes' reactions to the internal
     * and pressure forces of the last membrane step and to the contacts of
     * the last DEM step. */
    double ring_axial_force(unsigned int ring) const;
    double ring_torque(unsigned int ring) const;

  private:
    void check_step(double dt) const;

    fem::ExplicitMembrane membrane_;
    MembraneContact contact_;
    std::function<fem::RingMotion(double)> cap_motion_;
    unsigned int substeps_, step_in_cycle_ = 0;
    fem::NodalVectors contact_force_; ///< at the last DEM step [N]
    unsigned int n_contacts_ = 0;
  };
} // namespace torshear::coupling

#endif
