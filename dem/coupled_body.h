#ifndef TORSHEAR_DEM_COUPLED_BODY_H
#define TORSHEAR_DEM_COUPLED_BODY_H

#include "dem/particle_arrays.h"

#include <cstdint>
#include <string>
#include <vector>

namespace torshear::dem
{
  /**
   * @brief A body stepped with the particles and touching them, such as the
   * FE membrane (coupling/exchange/fe_membrane_body.h). The DEM knows it
   * only through this interface: one virtual call per step and phase of
   * velocity Verlet, none per contact. Its contact loop runs over the
   * particles' contiguous arrays.
   *
   * Order within DemSolver::step(): the particles' first half, then
   * first_half (the body moves to t + dt), the particles' forces, then
   * add_forces (its contact forces on the particles at the new positions,
   * their reactions on itself, its own internal forces), the particles'
   * second half, then second_half.
   */
  class CoupledBody
  {
  public:
    virtual ~CoupledBody() = default;
    virtual void first_half(double time, double dt) = 0;
    virtual void add_forces(ParticleArrays &particles, double dt) = 0;
    virtual void second_half(double dt) = 0;
    /** @brief Elastic energy stored in the body and its contacts, and its
     * kinetic energy [J] (the solver's energy budget). */
    virtual double stored_energy() const = 0;
    /** @brief True if it may put work into the particles (a load or a
     * prescribed motion); the energy watchdog is idle while one does. */
    virtual bool drives() const { return true; }
    /** @brief Its name in messages and reports. */
    virtual std::string name() const = 0;
    /** @brief What a continuation needs to go on bitwise, written into the
     * solver's checkpoints ("attached/coupled body k"); empty: nothing. */
    virtual std::vector<double> state() const { return {}; }
    /** @brief Restores state() (from a checkpoint loaded before or after
     * the body is attached); InputError naming what does not fit. */
    virtual void set_state(const std::vector<double> &) {}
    /** @brief The force along z it applied to the particles tagged
     * `group` (a motion group's members) at the last step, contacts and
     * seals together [N]; 0 by default. */
    virtual double axial_force_on_group(std::uint16_t /*group*/) const
    {
      return 0.0;
    }
    /** @brief The same for the torque about z [N m]: what it takes from a
     * twisted cap is minus this (the FE membrane's seal and contacts). */
    virtual double torque_on_group(std::uint16_t /*group*/) const
    {
      return 0.0;
    }
    /** @brief One line of its state for the log (contacts, loads); empty
     * by default. */
    virtual std::string summary() const { return std::string(); }
    /** @brief Its fields beside the particles' snapshot number `index` at
     * `time` [s] in `directory` (nothing by default). A restart writes the
     * same indices again from the one after the checkpoint. */
    virtual void write_snapshot(const std::string & /*directory*/,
                                unsigned int /*index*/, double /*time*/)
    {}
  };
} // namespace torshear::dem

#endif
