#ifndef TORSHEAR_FEM_MEMBRANE_EXPLICIT_MEMBRANE_H
#define TORSHEAR_FEM_MEMBRANE_EXPLICIT_MEMBRANE_H

#include "fem/membrane/membrane_forces.h"

#include <array>
#include <functional>
#include <vector>

namespace torshear::fem
{
  /** @brief How a node of the membrane is held. */
  enum class NodeHold : unsigned char
  {
    free,       ///< moves under its forces
    axial_held, ///< its height follows its ring; radial and hoop free
    sealed,     ///< follows its ring rigidly (gripped by a rubber ring)
  };

  /** @brief The rigid motion of a ring (the base or the cap's rim). */
  struct RingMotion
  {
    double angle = 0.0;                           ///< twist about z [rad]
    std::array<double, 3> shift{{0.0, 0.0, 0.0}}; ///< translation [m]
  };

  /**
   * @brief The latex membrane as explicit lumped-mass dynamics
   * (docs/theory/membrane.md): central differences in time, mass-
   * proportional damping, a follower cell pressure, nodes sealed to the base
   * (ring 0) or to the cap (ring 1). It is stepped with the DEM's step,
   * which is far below its own stable step (stable_time_step()).
   */
  class ExplicitMembrane
  {
  public:
    ExplicitMembrane(MembraneKernelData kernel, SvkMembraneMaterial material);

    /** @brief Holds the nodes whose reference height satisfies `where`. */
    void hold(unsigned int ring, NodeHold how,
              const std::function<bool(double z)> &where);
    void set_ring_motion(unsigned int ring, const RingMotion &motion);
    void set_pressure(double p) { pressure_ = p; } ///< on the outer face [Pa]
    double pressure() const { return pressure_; }
    void set_mass_damping(double c) { damping_ = c; } ///< [1/s]
    /** @brief Forces added at every step (contacts, loads) [N]. */
    NodalVectors &external_force() { return external_; }

    /** @brief Critical step of the lumped central-difference scheme, with
     * safety 0.5: 0.5 h_min / c_d [s]. */
    double stable_time_step() const;
    /** @brief The same at the current stretch: per cell edge of reference
     * length L0 stretched by lambda = L / L0 > 1, SVK's tangent wave speed
     * grows by sqrt((3 lambda^2 - 1) / 2), so the step is 0.5 min L0 /
     * (c_d sqrt((3 lambda^2 - 1) / 2)) over the edges [s]. */
    double current_stable_time_step() const;
    /** @brief One leapfrog step: forces at x_n (external_force() as set),
     * then velocities to n+1/2 and positions to n+1. */
    void step(double dt);

    /**
     * @brief The leapfrog's parts, for stepping with the DEM: drift
     * (positions by dt with the current velocities, held nodes at their
     * rings), evaluate_forces (internal, pressure and external_force() at
     * the current positions) and kick (velocities by h with those forces,
     * mass damping at the kick's midpoint). step(dt) is evaluate_forces,
     * kick(dt), drift(dt).
     */
    void drift(double dt);
    void evaluate_forces();
    void kick(double h);
    /** @brief Velocities by h f / m for the given forces only (no damping,
     * held components untouched): a contact impulse. */
    void kick_with(const NodalVectors &f, double h);
    /** @brief Positions, velocities and the forces of the last evaluation
     * as saved (a restart: the seals' reactions are read from those forces
     * until the next evaluation); throws InputError if their sizes are not
     * the mesh's. */
    void restore(const NodalVectors &position, const NodalVectors &velocity,
                 const NodalVectors &force);
    /** @brief Nodal forces of the last evaluate_forces() [N]. */
    const NodalVectors &force() const { return force_; }
    /** @brief The smallest nodal mass [kg]. */
    double min_mass() const;
    /**
     * @brief Dynamic relaxation to static equilibrium: steps until the
     * largest free nodal force is below `tolerance` times the largest
     * internal nodal force; returns that ratio (throws ConvergenceError
     * after `max_steps`).
     */
    double relax(double dt, double tolerance, unsigned int max_steps);

    /** @brief Torque about z that ring `ring` applies to the membrane [N m]
     * (its sealed nodes' reactions at the last force evaluation). */
    double ring_torque(unsigned int ring) const;
    /** @brief Force along z that the ring applies to the membrane [N]. */
    double ring_axial_force(unsigned int ring) const;
    /** @brief How node n is held, and by which ring. */
    NodeHold hold_of(unsigned int n) const { return hold_[n]; }
    unsigned int ring_of(unsigned int n) const { return ring_[n]; }

    const MembraneKernelData &kernel() const { return kernel_; }
    const SvkMembraneMaterial &material() const { return material_; }
    const NodalVectors &position() const { return position_; }
    const NodalVectors &velocity() const { return velocity_; }
    const std::vector<double> &mass() const { return mass_; }
    double kinetic_energy() const;

  private:
    void place_held(unsigned int n);
    double free_residual() const;

    MembraneKernelData kernel_;
    SvkMembraneMaterial material_;
    std::vector<double> mass_;
    NodalVectors position_, velocity_, force_, external_;
    std::vector<NodeHold> hold_;
    std::vector<unsigned char> ring_;
    std::array<RingMotion, 2> motion_;
    double pressure_ = 0.0, damping_ = 0.0;
  };
} // namespace torshear::fem

#endif
