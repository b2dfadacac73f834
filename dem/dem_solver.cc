#include "dem/dem_solver.h"

#include "dem/watchdog.h"

#include "common/errors.h"
#include "dem/pair_forces.h"
#include "dem/particle_insertion.h"
#include "dem/particle_io.h"
#include "dem/time_step.h"
#include "dem/velocity_verlet.h"
#include "dem/wall_forces.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace torshear::dem
{
  namespace internal
  {
    template <class Law>
    LawTables<Law> make_tables(const MaterialTable &m,
                               const std::vector<unsigned int> &wall_materials,
                               const bool allow_tension,
                               const bool tangential_damping)
    {
      LawTables<Law> t;
      const unsigned int n = m.n_types();
      for (unsigned int a = 0; a < n; ++a)
        for (unsigned int b = 0; b < n; ++b)
          t.pairs.push_back(
            Law::make_params(m.pair(a, b), allow_tension, tangential_damping));
      for (const unsigned int w : wall_materials)
        {
          t.walls.emplace_back();
          for (unsigned int a = 0; a < n; ++a)
            t.walls.back().push_back(Law::make_params(m.pair(a, w),
                                                      allow_tension,
                                                      tangential_damping));
        }
      return t;
    }

    std::string resolve(const std::string &dir, const std::string &file)
    {
      if (file.empty() || file[0] == '/')
        return file;
      return dir + "/" + file;
    }
  } // namespace internal

  DemSolver::DemSolver(const DemParameters &parameters,
                       const ParticleArrays *initial)
    : parameters_(parameters)
    , energy_watchdog_(parameters.energy_factor, parameters.energy_window)
  {
    parameters_.validate();
    materials_.set_materials(parameters_.materials);
    law_ = make_law(parameters_.law);
    setup_walls();
    load_particles(initial);
    index_particles();
    assign_groups();

    n_threads_ = parameters_.n_threads > 0 ?
                   parameters_.n_threads :
                   static_cast<unsigned int>(std::max(1, omp_get_num_procs()));
    setup_time_step();

    wall_histories_.resize(planes_.size() + cylinders_.size());
    for (auto &h : wall_histories_)
      h.resize(particles_.size());
    neighbors_.skin = parameters_.skin;
    prescribed_.assign(motion_groups_.size() + 1, 0);
    for (std::size_t k = 0; k < motion_groups_.size(); ++k)
      prescribed_[k + 1] = motion_groups_[k].integrated() ? 0 : 1;
    for (auto &g : motion_groups_)
      g.impose(particles_, index_of_id_, 0.0, 0.0);
    rebuild_neighbors();
    try
      {
        compute_forces();
      }
    catch (const PhysicsError &e)
      {
        if (initial != nullptr)
          throw; // a state handed over by a previous stage
        // particles of the .prm (insertion or file) placed where the
        // watchdog refuses them: the input's fault, before any output
        throw InputError(std::string("the particles of the .prm start in a "
                                     "state the watchdog refuses (check "
                                     "'dem/particles' against 'dem/walls' and "
                                     "'dem/watchdog'): ") +
                         e.what());
      }
    for (auto &g : motion_groups_)
      g.finish_step(particles_, index_of_id_, parameters_.gravity[2], dt_,
                    time_, false);
  }


  void DemSolver::setup_walls()
  {
    std::vector<unsigned int> wall_materials;
    for (unsigned int k = 0; k < parameters_.planes.size(); ++k)
      {
        WallPlane w = parameters_.planes[k].wall;
        const double norm = std::sqrt(w.nx * w.nx + w.ny * w.ny + w.nz * w.nz);
        w.nx /= norm;
        w.ny /= norm;
        w.nz /= norm;
        w.material = materials_.index_of(parameters_.planes[k].material,
                                         "dem/walls/plane " +
                                           std::to_string(k) + "/material");
        wall_materials.push_back(w.material);
        planes_.push_back(w);
      }
    for (unsigned int k = 0; k < parameters_.cylinders.size(); ++k)
      {
        WallCylinder w = parameters_.cylinders[k].wall;
        w.material = materials_.index_of(parameters_.cylinders[k].material,
                                         "dem/walls/cylinder " +
                                           std::to_string(k) + "/material");
        wall_materials.push_back(w.material);
        cylinders_.push_back(w);
      }
    plane_forces_.assign(planes_.size(), {{0.0, 0.0, 0.0}});
    std::visit(
      [&](const auto &law) {
        using Law = std::decay_t<decltype(law)>;
        tables_ = internal::make_tables<Law>(materials_, wall_materials,
                                             parameters_.allow_tension,
                                             parameters_.tangential_damping);
      },
      law_);
  }

  void DemSolver::load_particles(const ParticleArrays *initial)
  {
    if (initial != nullptr)
      particles_ = *initial;
    else if (parameters_.particle_source == ParticleSource::csv)
      read_particle_csv(internal::resolve(parameters_.input_directory,
                                          parameters_.csv_file),
                        materials_, particles_);
    else
      {
        const unsigned int m =
          materials_.index_of(parameters_.insertion.material,
                              "dem/particles/insertion/material");
        insert_particles(parameters_.insertion, m,
                         materials_.material(m).density, particles_);
      }
    if (particles_.size() == 0)
      throw InputError("the run has no particles ('dem/particles').");
    particles_.n_local = particles_.size();
    for (unsigned int i = 0; i < particles_.size(); ++i)
      if (particles_.type[i] >= materials_.n_types())
        throw InputError("particle " + std::to_string(particles_.id[i]) +
                         " has material index " +
                         std::to_string(particles_.type[i]) + " outside [0, " +
                         std::to_string(materials_.n_types() - 1) + "].");
    for (const auto id : parameters_.tracked_ids)
      if (id >= particles_.size())
        throw InputError(out_of_range_message(
          "dem/output/tracked particles", std::to_string(id), "-",
          "[0, " + std::to_string(particles_.size() - 1) + "]"));
  }

  void DemSolver::assign_groups()
  {
    // groups: every particle free, then the selections in order (a later
    // group takes a particle from an earlier one), then the members captured
    std::fill(particles_.group.begin(), particles_.group.end(), 0);
    for (unsigned int k = 0; k < parameters_.motion_groups.size(); ++k)
      {
        const auto &spec = parameters_.motion_groups[k];
        const auto tag = static_cast<std::uint16_t>(k + 1);
        if (!spec.member_ids.empty())
          {
            for (const auto id : spec.member_ids)
              if (id < index_of_id_.size() &&
                  particles_.id[index_of_id_[id]] == id)
                particles_.group[index_of_id_[id]] = tag;
              else
                throw InputError("motion group " + std::to_string(k) +
                                 " names particle " + std::to_string(id) +
                                 ", which the run does not have.");
            continue;
          }
        for (unsigned int i = 0; i < particles_.size(); ++i)
          if (particles_.id[i] >= spec.id_min &&
              particles_.id[i] <= spec.id_max &&
              particles_.z[i] >= spec.z_min && particles_.z[i] <= spec.z_max)
            particles_.group[i] = tag;
      }
    for (unsigned int k = 0; k < parameters_.motion_groups.size(); ++k)
      {
        const auto &spec = parameters_.motion_groups[k];
        MotionGroup g = spec.motion;
        g.capture(particles_, static_cast<std::uint16_t>(k + 1));
        if (g.member_ids.empty())
          throw InputError("'dem/motion/group " + std::to_string(k) +
                           "' selects no particle (ids [" +
                           std::to_string(spec.id_min) + ", " +
                           std::to_string(spec.id_max) + "], z in [" +
                           std::to_string(spec.z_min) + ", " +
                           std::to_string(spec.z_max) + "] m).");
        motion_groups_.push_back(g);
      }
  }

  void DemSolver::index_particles()
  {
    max_radius_ =
      *std::max_element(particles_.radius.begin(), particles_.radius.end());
    std::uint64_t max_id = 0;
    for (const auto id : particles_.id)
      max_id = std::max(max_id, id);
    index_of_id_.assign(max_id + 1, 0);
    for (unsigned int i = 0; i < particles_.size(); ++i)
      index_of_id_[particles_.id[i]] = i;
  }

  void DemSolver::setup_time_step()
  {
    dt_rayleigh_ = 1.0e300;
    double max_speed = 0.0;
    for (unsigned int i = 0; i < particles_.size(); ++i)
      {
        const Material &m = materials_.material(particles_.type[i]);
        dt_rayleigh_ =
          std::min(dt_rayleigh_,
                   dem::rayleigh_time_step(particles_.radius[i],
                                           m.young_modulus, m.poisson_ratio,
                                           m.density));
        max_speed =
          std::max(max_speed, std::sqrt(particles_.vx[i] * particles_.vx[i] +
                                        particles_.vy[i] * particles_.vy[i] +
                                        particles_.vz[i] * particles_.vz[i]));
      }
    // Hertz contact time of the smallest particle against the stiffest
    // partner at twice the largest speed (head-on), at least 0.1 m/s.
    const double impact_speed = std::max(2.0 * max_speed, 0.1);
    dt_hertz_ = 1.0e300;
    for (unsigned int i = 0; i < particles_.size(); ++i)
      for (unsigned int b = 0; b < materials_.n_types(); ++b)
        {
          const double e_star = materials_.pair(particles_.type[i], b).e_star;
          dt_hertz_ =
            std::min(dt_hertz_, hertz_contact_time(particles_.mass[i],
                                                   particles_.radius[i], e_star,
                                                   impact_speed));
        }
    const double limit = std::min(0.3 * dt_rayleigh_, 0.2 * dt_hertz_);
    if (parameters_.time_step > 0.0)
      {
        dt_ = parameters_.time_step;
        if (dt_ > limit)
          {
            std::ostringstream range;
            range.precision(4);
            range << "(0, " << limit << "] (the smaller of 0.3 x Rayleigh "
                  << dt_rayleigh_ << " s and 0.2 x Hertz contact time "
                  << dt_hertz_ << " s)";
            std::ostringstream value;
            value.precision(6);
            value << dt_;
            throw InputError(out_of_range_message(
              "dem/simulation/time step", value.str(), "s", range.str(),
              "lower it or set it to 0 to use 'time step fraction'."));
          }
      }
    else
      dt_ = std::min(parameters_.time_step_fraction * dt_rayleigh_, limit);
    if (dt_ > 0.2 * dt_rayleigh_)
      warnings_.push_back("time step above 0.2 of the Rayleigh time step");
  }

  void DemSolver::rebuild_neighbors()
  {
    const unsigned int n = particles_.size();
    grid_.bin(particles_, n, 2.0 * max_radius_ + neighbors_.skin);
    const std::vector<unsigned int> &order = grid_.order();
    particles_.reorder(order);
    for (auto &h : wall_histories_)
      h.reorder(order);
    std::vector<unsigned int> new_index_of_old(n);
    for (unsigned int k = 0; k < n; ++k)
      new_index_of_old[order[k]] = k;
    neighbors_.rebuild(particles_, grid_, new_index_of_old);
    for (unsigned int i = 0; i < n; ++i)
      index_of_id_[particles_.id[i]] = i;
  }

  void DemSolver::compute_forces()
  {
    particles_.clear_forces();
    accumulator_.prepare(particles_, parameters_.n_force_partitions);
    tally_ = ContactTally();
    std::visit(
      [&](const auto &tables) {
        using Law = typename std::decay_t<decltype(tables)>::LawType;
        accumulate_pair_forces<Law>(tables.pairs, materials_.n_types(),
                                    particles_, neighbors_, dt_, accumulator_,
                                    n_threads_, tally_);
        accumulator_.reduce(particles_);
        for (unsigned int k = 0; k < planes_.size(); ++k)
          {
            plane_forces_[k] = {{0.0, 0.0, 0.0}};
            accumulate_wall_forces<Law>(tables.walls[k], planes_[k], particles_,
                                        wall_histories_[k], dt_, n_threads_,
                                        parameters_.n_force_partitions, tally_,
                                        plane_forces_[k].data(),
                                        parameters_.overlap_limit);
          }
        for (unsigned int k = 0; k < cylinders_.size(); ++k)
          {
            double force[3] = {0.0, 0.0, 0.0};
            const unsigned int w =
              static_cast<unsigned int>(planes_.size()) + k;
            accumulate_wall_forces<Law>(tables.walls[w], cylinders_[k],
                                        particles_, wall_histories_[w], dt_,
                                        n_threads_,
                                        parameters_.n_force_partitions, tally_,
                                        force, parameters_.overlap_limit);
          }
      },
      tables_);

    const auto &g = parameters_.gravity;
    bool sane = true; // the watchdog's test, fused into this loop
    for (unsigned int i = 0; i < particles_.n_local; ++i)
      {
        particles_.fx[i] += particles_.mass[i] * g[0];
        particles_.fy[i] += particles_.mass[i] * g[1];
        particles_.fz[i] += particles_.mass[i] * g[2];
        sane &= particle_sane(particles_, i, parameters_);
      }
    for (auto &b : bodies_)
      b->add_forces(particles_, dt_);
    for (auto &g : motion_groups_)
      g.add_forces(particles_, index_of_id_, dt_);
    if (!sane || tally_.worst_overlap_ratio > parameters_.overlap_limit)
      report_watchdog(particles_, parameters_, tally_, time_, n_steps_);
  }

  void DemSolver::step()
  {
    VelocityVerlet::first_half(particles_, dt_, n_threads_, prescribed_);
    for (auto &w : planes_)
      w.move(dt_);
    time_ += dt_;
    ++n_steps_;
    for (auto &g : motion_groups_)
      g.impose(particles_, index_of_id_, time_, dt_);
    if (neighbors_.needs_rebuild(particles_))
      rebuild_neighbors();
    for (auto &b : bodies_)
      b->first_half(time_, dt_);
    compute_forces();
    for (auto &g : motion_groups_)
      g.finish_step(particles_, index_of_id_, parameters_.gravity[2], dt_,
                    time_);
    VelocityVerlet::second_half(particles_, dt_, n_threads_, prescribed_);
    for (auto &b : bodies_)
      b->second_half(dt_);
    dissipated_ += tally_.dissipated_energy;
    if (energy_watchdog_.due(time_))
      watch_energy();
  }

  bool DemSolver::driven() const
  {
    for (const auto &w : planes_)
      if (w.vx != 0.0 || w.vy != 0.0 || w.vz != 0.0)
        return true;
    for (const auto &c : cylinders_)
      if (c.angular_velocity != 0.0)
        return true;
    for (const auto &g : motion_groups_)
      if (g.drives())
        return true;
    for (const auto &b : bodies_)
      if (b->drives())
        return true;
    return false;
  }

  void DemSolver::watch_energy()
  {
    const EnergyState e = energies();
    EnergyReading r;
    r.kinetic = e.kinetic_translational + e.kinetic_rotational;
    r.stored = e.elastic + e.coupled;
    r.total = e.total();
    energy_watchdog_.observe(r, driven(), particles_, time_, n_steps_);
  }

  void DemSolver::attach(std::shared_ptr<CoupledBody> body)
  {
    const auto loaded =
      loaded_state("coupled body " + std::to_string(bodies_.size()));
    if (!loaded.empty())
      {
        // a checkpoint loaded before it came: its state, and the loaded
        // particle forces already hold its contact forces
        body->set_state(loaded);
        bodies_.push_back(std::move(body));
        return;
      }
    body->add_forces(particles_, dt_);
    bodies_.push_back(std::move(body));
  }

  void DemSolver::run_steps(const unsigned long n)
  {
    for (unsigned long s = 0; s < n; ++s)
      step();
  }

  std::vector<ContactRecord> DemSolver::contact_forces() const
  {
    std::vector<ContactRecord> out;
    std::visit(
      [&](const auto &tables) {
        using Law = typename std::decay_t<decltype(tables)>::LawType;
        collect_pair_forces<Law>(tables.pairs, materials_.n_types(), particles_,
                                 neighbors_, time_step(), out);
      },
      tables_);
    return out;
  }

  std::vector<ContactRecord> DemSolver::wall_contact_forces() const
  {
    std::vector<ContactRecord> out;
    std::visit(
      [&](const auto &tables) {
        using Law = typename std::decay_t<decltype(tables)>::LawType;
        for (unsigned int k = 0; k < planes_.size(); ++k)
          collect_wall_forces<Law>(tables.walls[k], planes_[k], particles_,
                                   wall_histories_[k], time_step(), out);
        for (unsigned int k = 0; k < cylinders_.size(); ++k)
          {
            const unsigned int w =
              static_cast<unsigned int>(planes_.size()) + k;
            collect_wall_forces<Law>(tables.walls[w], cylinders_[k], particles_,
                                     wall_histories_[w], time_step(), out);
          }
      },
      tables_);
    return out;
  }

  EnergyState DemSolver::energies() const
  {
    EnergyState e;
    const auto &p = particles_;
    const auto &g = parameters_.gravity;
    for (unsigned int i = 0; i < p.n_local; ++i)
      {
        e.kinetic_translational +=
          0.5 * p.mass[i] *
          (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
        e.kinetic_rotational +=
          0.5 * p.inertia[i] *
          (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
        e.gravitational -=
          p.mass[i] * (g[0] * p.x[i] + g[1] * p.y[i] + g[2] * p.z[i]);
      }
    e.elastic = tally_.elastic_energy;
    e.dissipated = dissipated_;
    for (const auto &b : bodies_)
      e.coupled += b->stored_energy();
    return e;
  }

  std::string DemSolver::header() const
  {
    std::ostringstream h;
    h.precision(4);
    h << "torshear DEM\n"
      << "  particles: " << particles_.n_local
      << ", materials: " << materials_.n_types()
      << ", planes: " << planes_.size() << ", cylinders: " << cylinders_.size()
      << "\n"
      << "  contact law: " << law_name(law_) << "\n";
    std::visit(
      [&](const auto &law) {
        using Law = std::decay_t<decltype(law)>;
        h << "    normal: " << Law::NormalPolicy::reference << "\n"
          << "    damping: " << Law::DampingPolicy::reference << "\n"
          << "    tangential: " << Law::TangentialPolicy::reference << "\n"
          << "    rolling: " << Law::RollingPolicy::reference << "\n";
      },
      law_);
    h << "  time step: " << dt_ << " s (" << dt_ / dt_rayleigh_
      << " x Rayleigh " << dt_rayleigh_ << " s; Hertz contact time "
      << dt_hertz_ << " s)\n"
      << "  threads: " << n_threads_
      << " (force partitions: " << parameters_.n_force_partitions << ")\n";
    for (const auto &w : warnings_)
      h << "  warning: " << w << "\n";
    return h.str();
  }
} // namespace torshear::dem
