#ifndef TORSHEAR_DEM_DEM_SOLVER_H
#define TORSHEAR_DEM_DEM_SOLVER_H

#include "dem/cell_grid.h"
#include "dem/contact_law_registry.h"
#include "dem/contact_record.h"
#include "dem/contact_tally.h"
#include "dem/coupled_body.h"
#include "dem/dem_parameters.h"
#include "dem/energy_watchdog.h"
#include "dem/force_accumulator.h"
#include "dem/material_table.h"
#include "dem/neighbor_list.h"
#include "dem/pair_forces.h"
#include "dem/particle_arrays.h"
#include "dem/walls/wall_history.h"

#include <array>
#include <functional>
#include <map>
#include <memory>

#include <string>
#include <variant>
#include <vector>

namespace dealii::HDF5
{
  class File;
}

namespace torshear::dem
{
  /** @brief Per-pair parameter tables of one law (particles and walls). */
  template <class Law>
  struct LawTables
  {
    using LawType = Law;
    std::vector<typename Law::Params> pairs;              ///< n x n
    std::vector<std::vector<typename Law::Params>> walls; ///< per wall: n
  };

  template <class V>
  struct TablesOf;
  template <class... L>
  struct TablesOf<std::variant<L...>>
  {
    using type = std::variant<LawTables<L>...>;
  };
  using ActiveTables = TablesOf<ActiveLaw>::type;

  /** @brief Energy budget at one instant [J]. */
  struct EnergyState
  {
    double kinetic_translational = 0.0;
    double kinetic_rotational = 0.0;
    double elastic = 0.0;
    double gravitational = 0.0;
    double dissipated = 0.0; ///< cumulative since the start
    double coupled = 0.0;    ///< stored in coupled bodies (CoupledBody)
    double total() const
    {
      return kinetic_translational + kinetic_rotational + elastic +
             gravitational + dissipated + coupled;
    }
  };

  /**
   * @brief Owns the state of one DEM run and advances it; holds the step
   * order only (docs/architecture.md). Prints and writes nothing.
   */
  class DemSolver
  {
  public:
    /**
     * @brief Builds the run: materials, law, walls, particles (from the
     * parameters, or `initial` if given), motion groups and the time step.
     * Throws InputError for anything unusable, before any output exists.
     */
    explicit DemSolver(const DemParameters &parameters,
                       const ParticleArrays *initial = nullptr);

    /**
     * @brief Steps `body` with the particles from now on (dem/
     * coupled_body.h); its contact forces at the current state are added
     * to the particles' forces at once, unless a loaded checkpoint holds
     * its state ("coupled body k"): then that state is restored, and the
     * loaded forces already hold its contacts.
     */
    void attach(std::shared_ptr<CoupledBody> body);
    const std::vector<std::shared_ptr<CoupledBody>> &coupled_bodies() const
    {
      return bodies_;
    }

    /**
     * @brief A state kept outside the solver that a continuation needs
     * (the twist recorder's running means): `read` is called at every
     * checkpoint and its numbers stored as "attached/<name>", beside the
     * coupled bodies' state() ("coupled body k", restored by the solver).
     */
    void attach_state(const std::string &name,
                      std::function<std::vector<double>()> read);
    /** @brief The attached state `name` of the checkpoint loaded last
     * (empty: none, or no such state in it). */
    std::vector<double> loaded_state(const std::string &name) const;

    /** @brief Advances by one time step. */
    void step();

    /** @brief Advances until time() >= end_time (or by n steps). */
    void run_steps(unsigned long n);

    double time() const { return time_; }
    double time_step() const { return dt_; }
    unsigned long n_steps() const { return n_steps_; }
    double rayleigh_time_step() const { return dt_rayleigh_; }
    unsigned int n_threads() const { return n_threads_; }

    const ParticleArrays &particles() const { return particles_; }
    ParticleArrays &particles() { return particles_; }
    const MaterialTable &materials() const { return materials_; }
    const NeighborList &neighbors() const { return neighbors_; }
    const DemParameters &parameters() const { return parameters_; }
    const std::vector<WallPlane> &planes() const { return planes_; }
    const std::vector<MotionGroup> &motion_groups() const
    {
      return motion_groups_;
    }

    /** @brief Local index of a global id. */
    unsigned int index_of(const std::uint64_t id) const
    {
      return index_of_id_[id];
    }

    /** @brief Energy budget at the current time. */
    EnergyState energies() const;

    /** @brief Tally of the last force evaluation. */
    const ContactTally &last_tally() const { return tally_; }

    /** @brief Force of the particles on plane k at the last step [N]. */
    const std::array<double, 3> &plane_force(unsigned int k) const
    {
      return plane_forces_[k];
    }

    /** @brief Run header: law and policy references, time step, warnings. */
    std::string header() const;

    /**
     * @brief Forces of every touching particle pair at the current state,
     * evaluated with copies of the contact history (nothing is modified).
     */
    std::vector<ContactRecord> contact_forces() const;

    /**
     * @brief The same for the particles touching walls (planes, then
     * cylinders): id_j is wall_partner_id (dem/wall_forces.h) and the
     * partner "centre" the nearest point of the wall surface.
     */
    std::vector<ContactRecord> wall_contact_forces() const;

    /**
     * @brief Observer API: visits the touching particle pairs (i, j) of the
     * neighbour list for which select(i, j) holds, with their kinematics
     * and the force of the run's law evaluated on copies of the contact
     * history (nothing is modified; serial, outside the time loop).
     * select(i, j) runs before any geometry, so a cheap filter keeps a
     * partial sweep cheap; visit(i, j, kin, force) receives the pair
     * (dem/pair_forces.h). The band and plane torques of the specimen
     * (dem/specimen/boundary_torques.h) are such sweeps.
     */
    template <class Select, class Visit>
    void visit_touching_pairs(Select &&select, Visit &&visit) const;

    /**
     * @brief Writes the complete state (particles, forces, contact list and
     * history, wall histories and positions, motion references, time) to an
     * HDF5 file, via a temporary name renamed at the end, so that a crash
     * never leaves a corrupt checkpoint (docs/theory/checkpoint.md).
     */
    void save_checkpoint(const std::string &file_name) const;

    /**
     * @brief The inputs the state is made from (InputsRecord::text(), the
     * caller's), written into every checkpoint from now on so that a reuse
     * can be checked (read_checkpoint_inputs).
     */
    void set_inputs_record(const std::string &text) { inputs_record_ = text; }

    /**
     * @brief Restores a state written by save_checkpoint() into a solver
     * built from the same .prm; the continuation is bitwise identical to an
     * uninterrupted run. InputError if the file is missing or does not
     * match the run (materials, walls, groups, time step).
     */
    void load_checkpoint(const std::string &file_name);

    /** @brief Forces a neighbour list rebuild (and re-sort) now. */
    void rebuild_neighbors();
    /** True if a wall, motion group or coupled body may do work now. */
    bool driven() const;

  private:
    /** The energy watchdog's reading, when one is due. */
    void watch_energy();
    /** The reads of load_checkpoint after its checks (deal.II's HDF5). */
    void read_checkpoint_state(const std::string &file_name);
    /** Walls' and groups' states from an open checkpoint; the damage found
     * ("" if none), thrown by the caller once the file is closed. */
    std::string read_wall_and_group_states(dealii::HDF5::File &f);
    /** The attached states of a checkpoint (loaded_state), and the coupled
     * bodies' among them restored. */
    void read_attached_states(const std::string &file_name);
    void write_attached_states(dealii::HDF5::File &f) const;
    void compute_forces();
    void setup_time_step();
    /** Rebuilds index_of_id_ and max_radius_ from the particle arrays. */
    void index_particles();
    /** The plane and cylinder walls, normalised, and the contact tables. */
    void setup_walls();
    /** The particles: @p initial, the CSV file or the insertion. */
    void load_particles(const ParticleArrays *initial);
    /** Group tags from the selections in order, then the groups captured. */
    void assign_groups();

    DemParameters parameters_;
    MaterialTable materials_;
    ActiveLaw law_;
    ActiveTables tables_;
    ParticleArrays particles_;
    CellGrid grid_;
    NeighborList neighbors_;
    ForceAccumulator accumulator_;
    std::vector<WallPlane> planes_;
    std::vector<WallCylinder> cylinders_;
    std::vector<WallHistory> wall_histories_; ///< planes, then cylinders
    std::vector<std::array<double, 3>> plane_forces_;
    std::vector<MotionGroup> motion_groups_;
    std::vector<std::shared_ptr<CoupledBody>> bodies_;
    std::vector<std::pair<std::string, std::function<std::vector<double>()>>>
      attached_;
    std::map<std::string, std::vector<double>> loaded_attached_;
    std::vector<std::uint8_t> prescribed_; ///< per group index: not integrated
    std::vector<unsigned int> index_of_id_;
    ContactTally tally_;
    EnergyWatchdog energy_watchdog_;
    std::vector<std::string> warnings_;
    std::string inputs_record_;

    unsigned int n_threads_ = 1;
    double dt_ = 0.0;
    double dt_rayleigh_ = 0.0;
    double dt_hertz_ = 0.0;
    double time_ = 0.0;
    double dissipated_ = 0.0;
    double max_radius_ = 0.0;
    unsigned long n_steps_ = 0;
  };

  /**
   * @brief Reads only the particles (and the time [s]) of a checkpoint,
   * e.g. the end state of the previous preparation phase. InputError if
   * the file is missing or not a checkpoint.
   */
  void read_checkpoint_particles(const std::string &file_name,
                                 ParticleArrays &p, double &time);

  template <class Select, class Visit>
  void DemSolver::visit_touching_pairs(Select &&select, Visit &&visit) const
  {
    std::visit(
      [&](const auto &tables) {
        using Law = typename std::decay_t<decltype(tables)>::LawType;
        dem::visit_touching_pairs<Law>(tables.pairs, materials_.n_types(),
                                       particles_, neighbors_, time_step(),
                                       select, visit);
      },
      tables_);
  }

  /**
   * @brief The inputs record stored in a checkpoint (set_inputs_record); empty
   * when it has none (written before records, or by a caller without one).
   * InputError if the file is missing or not a checkpoint.
   */
  std::string read_checkpoint_inputs(const std::string &file_name);

  /** @brief The body_state() of every motion group of a checkpoint. */
  std::vector<std::vector<double>>
  read_checkpoint_motion_states(const std::string &file_name);
} // namespace torshear::dem

#endif
