#ifndef TORSHEAR_COUPLING_EXCHANGE_FE_MEMBRANE_BODY_H
#define TORSHEAR_COUPLING_EXCHANGE_FE_MEMBRANE_BODY_H

#include "coupling/exchange/membrane_contact.h"
#include "dem/coupled_body.h"
#include "fem/membrane/explicit_membrane.h"
#include "fem/membrane/membrane_output.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>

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

    /** @brief The particles of `group` (the cap's rigid body) take the
     * reactions of ring 1: the membrane's pull along z and its torque about
     * z, spread over them (docs/theory/membrane.md, "Seals"). */
    void react_on_group(std::uint16_t group) { react_group_ = group; }

    /** @brief Its VTU snapshots (membrane_NNNNN.vtu, membrane.pvd) beside
     * the particles' from now on, for the membrane meshed as `mesh`. */
    void enable_snapshots(const dealii::Triangulation<2, 3> &mesh);
    void write_snapshot(const std::string &directory, unsigned int index,
                        double time) override;

    void first_half(double time, double dt) override;
    void add_forces(dem::ParticleArrays &particles, double dt) override;
    void second_half(double dt) override;
    double stored_energy() const override;
    std::string name() const override { return "FE membrane"; }
    std::string summary() const override;
    /** @brief On the cap's rigid body (react_on_group's): the contacts with
     * its particles and the seal's pull [N]; 0 for another group. */
    double axial_force_on_group(std::uint16_t group) const override;
    /** @brief The same for the torque about z [N m]. */
    double torque_on_group(std::uint16_t group) const override;
    /** @brief The step within the membrane's cycle and the cycle's length,
     * then the nodes' positions, velocities and last evaluated forces
     * (x, y, z of each). */
    std::vector<double> state() const override;
    void set_state(const std::vector<double> &state) override;

    const fem::ExplicitMembrane &membrane() const { return membrane_; }
    fem::ExplicitMembrane &membrane() { return membrane_; }
    const MembraneContact &contact() const { return contact_; }
    MembraneContact &contact() { return contact_; }
    unsigned int n_contacts() const { return n_contacts_; }
    /** @brief Force along z and torque about z that ring `ring` applies
     * to the membrane [N], [N m]: the held nodes' reactions to the internal
     * and pressure forces of the last membrane step and to the contacts of
     * the last DEM step. */
    double ring_axial_force(unsigned int ring) const;
    double ring_torque(unsigned int ring) const;

    /**
     * @brief Adaptive cycle: after each membrane step the next cycle is the
     * longest whose step keeps 0.8 of both limits (the stable step and
     * half the stiffest contact's period limit), which change as the
     * grains press in; a step beyond twice a limit (past the safety
     * factors in both) is still the PhysicsError. Off: a step beyond a
     * limit is the error.
     */
    void adapt_substeps(bool on) { adaptive_ = on; }
    unsigned int substeps() const { return substeps_; }

  private:
    /** The longest membrane step both limits allow now [s]. */
    double step_limit() const;
    /** PhysicsError naming both limits if step h exceeds `factor` x the
     * limit (step_limit()). */
    void check_step(double h, double factor, double limit) const;
    /** Ring 1's reactions added to the particles of react_group_; returns
     * the pull along z [N] and the torque about z [N m] added. */
    std::array<double, 2> react_on_cap(dem::ParticleArrays &particles) const;
    /** Sum of fz over the particles of react_group_ [N]. */
    double group_fz(const dem::ParticleArrays &particles) const;
    /** Sum of x fy - y fx over the particles of react_group_ [N m]. */
    double group_mz(const dem::ParticleArrays &particles) const;

    fem::ExplicitMembrane membrane_;
    MembraneContact contact_;
    std::function<fem::RingMotion(double)> cap_motion_;
    unsigned int substeps_, step_in_cycle_ = 0;
    fem::NodalVectors contact_force_; ///< at the last DEM step [N]
    unsigned int n_contacts_ = 0;
    int react_group_ = -1;           ///< -1: none
    double group_axial_force_ = 0.0; ///< on react_group_ at the last step
    double group_torque_ = 0.0;      ///< the same about z [N m]
    bool adaptive_ = false;
    std::shared_ptr<dealii::Triangulation<2, 3>> mesh_; ///< for snapshots
    std::shared_ptr<fem::MembraneOutput> output_;
    std::string output_directory_;
  };
} // namespace torshear::coupling

#endif
