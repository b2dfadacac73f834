#ifndef TORSHEAR_COUPLING_EXCHANGE_FE_MEMBRANE_BODY_H
#define TORSHEAR_COUPLING_EXCHANGE_FE_MEMBRANE_BODY_H

#include "coupling/exchange/membrane_contact.h"
#include "dem/coupled_body.h"
#include "fem/membrane/explicit_membrane.h"

#include <functional>

namespace torshear::coupling
{
  /**
   * @brief The FE membrane stepped with the DEM (dem::CoupledBody): the
   * explicit membrane (fem/membrane) in velocity Verlet with the particles'
   * step, its contacts with the particles (MembraneContact), its cap ring
   * following the cap's rigid motion (a function of time given by the
   * specimen; the base ring stays where it is).
   */
  class FeMembraneBody : public dem::CoupledBody
  {
  public:
    FeMembraneBody(fem::ExplicitMembrane membrane, double contact_modulus,
                   double skin, double restitution = 1.0);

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

  private:
    fem::ExplicitMembrane membrane_;
    MembraneContact contact_;
    std::function<fem::RingMotion(double)> cap_motion_;
    unsigned int n_contacts_ = 0;
  };
} // namespace torshear::coupling

#endif
