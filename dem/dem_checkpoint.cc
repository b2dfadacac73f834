// Checkpoint and restart of DemSolver in HDF5 (docs/theory/checkpoint.md).
#include "common/errors.h"
#include "common/file_checksum.h"
#include "dem/dem_solver.h"
#include "dem/hdf5_checks.h"

#include <deal.II/base/hdf5.h>

#include <algorithm>
#include <cstdio>
#include <hdf5.h>

#include <filesystem>
#include <sstream>

namespace torshear::dem
{
  namespace internal
  {
    template <class T>
    std::vector<unsigned int> to_unsigned(const std::vector<T> &v)
    {
      return std::vector<unsigned int>(v.begin(), v.end());
    }
    template <class T>
    void from_unsigned(const std::vector<unsigned int> &u, std::vector<T> &v)
    {
      v.assign(u.begin(), u.end());
    }
    const char *const double_fields[] = {
      "x",  "y",      "z",    "vx",      "vy",       "vz",         "wx",
      "wy", "wz",     "fx",   "fy",      "fz",       "tx",         "ty",
      "tz", "radius", "mass", "inertia", "inv_mass", "inv_inertia"};
    const char *const double_units[] = {
      "m",     "m",     "m",  "m/s",    "m/s",  "m/s",       "rad/s",
      "rad/s", "rad/s", "N",  "N",      "N",    "N m",       "N m",
      "N m",   "m",     "kg", "kg m^2", "1/kg", "1/(kg m^2)"};
    /** History arrays of a contact list or wall, by dataset name. */
    template <class H>
    std::vector<std::pair<const char *, std::vector<double> *>> history(H &h)
    {
      return {{"spring_x", &h.spring_x}, {"spring_y", &h.spring_y},
              {"spring_z", &h.spring_z}, {"roll_x", &h.roll_x},
              {"roll_y", &h.roll_y},     {"roll_z", &h.roll_z}};
    }

    std::vector<std::vector<double> *> double_arrays(ParticleArrays &p)
    {
      return {&p.x,      &p.y,    &p.z,       &p.vx,       &p.vy,
              &p.vz,     &p.wx,   &p.wy,      &p.wz,       &p.fx,
              &p.fy,     &p.fz,   &p.tx,      &p.ty,       &p.tz,
              &p.radius, &p.mass, &p.inertia, &p.inv_mass, &p.inv_inertia};
    }

    /** InputError naming the file unless `size` is `expected`. */
    void require_size(const std::string &file, const std::string &what,
                      const std::size_t size, const std::size_t expected)
    {
      if (size != expected)
        throw InputError("checkpoint '" + file + "' is damaged: " + what +
                         " has " + std::to_string(size) + " entries, not " +
                         std::to_string(expected) + ".");
    }

    /** The format attribute, read safely; InputError unless it is ours. */
    void require_format(const std::string &file)
    {
      if (!std::filesystem::exists(file))
        throw InputError("checkpoint '" + file + "' does not exist.");
      // before HDF5 parses it: HDF5 1.10.8 reads past a buffer on some
      // damaged object headers (docs/verification/fuzzing.md)
      std::string why;
      if (file_checksum::verify(file, why) == file_checksum::Status::damaged)
        throw InputError("checkpoint '" + file + "' is damaged: " + why +
                         " (a flipped byte, an interrupted copy). Resume "
                         "from an earlier checkpoint or rebuild it.");
      bool found = false;
      if (read_string_attribute(file, "format", found) !=
          "torshear dem checkpoint 1")
        throw InputError("'" + file + "' is not a torshear checkpoint.");
      check_dataset_shapes(file);
    }

    void check_particles(const std::string &file, const ParticleArrays &p)
    {
      const std::size_t n = p.id.size();
      for (const auto *v : double_arrays(const_cast<ParticleArrays &>(p)))
        require_size(file, "a particle array", v->size(), n);
      require_size(file, "particles/type", p.type.size(), n);
      require_size(file, "particles/group", p.group.size(), n);
    }

    void check_neighbors(const std::string &file, const NeighborList &nl,
                         const std::size_t n)
    {
      require_size(file, "neighbors/first", nl.first.size(), n + 1);
      for (std::size_t i = 0; i < n; ++i)
        if (nl.first[i] > nl.first[i + 1])
          throw InputError("checkpoint '" + file +
                           "' is damaged: neighbors/first decreases.");
      const std::size_t m = nl.first[n];
      require_size(file, "neighbors/partner", nl.partner.size(), m);
      for (const auto j : nl.partner)
        if (j >= n)
          throw InputError("checkpoint '" + file +
                           "' is damaged: neighbors/partner names particle " +
                           std::to_string(j) + " of " + std::to_string(n) +
                           ".");
      if (m > 0)
        {
          require_size(file, "neighbors/touching", nl.touching.size(), m);
          for (const auto &h : history(const_cast<NeighborList &>(nl)))
            require_size(file, std::string("neighbors/") + h.first,
                         h.second->size(), m);
        }
      require_size(file, "neighbors/x0", nl.x0.size(), n);
      require_size(file, "neighbors/y0", nl.y0.size(), n);
      require_size(file, "neighbors/z0", nl.z0.size(), n);
    }

    /** The datasets read_particles opens. */
    std::vector<std::string> particle_paths()
    {
      std::vector<std::string> paths;
      for (const char *name : double_fields)
        paths.push_back(std::string("particles/") + name);
      for (const char *name : {"id", "type", "group"})
        paths.push_back(std::string("particles/") + name);
      return paths;
    }

    /** The datasets of walls and motion groups load_checkpoint opens. */
    std::vector<std::string> state_paths(const std::size_t n_walls,
                                         const std::size_t n_planes,
                                         const std::size_t n_groups)
    {
      std::vector<std::string> paths = particle_paths();
      for (const char *name : {"first", "x0", "y0", "z0"})
        paths.push_back(std::string("neighbors/") + name);
      for (std::size_t k = 0; k < n_walls; ++k)
        {
          const std::string w = "walls/wall " + std::to_string(k) + "/";
          for (const char *name : {"spring_x", "spring_y", "spring_z", "roll_x",
                                   "roll_y", "roll_z", "touching"})
            paths.push_back(w + name);
          if (k < n_planes)
            paths.push_back(w + "point");
        }
      for (std::size_t k = 0; k < n_groups; ++k)
        for (const char *name :
             {"member_ids", "x_ref", "y_ref", "z_ref", "body_state"})
          paths.push_back("motion/group " + std::to_string(k) + "/" + name);
      return paths;
    }

    void read_particles(dealii::HDF5::File &f, ParticleArrays &p)
    {
      auto g = f.open_group("particles");
      const auto arrays = double_arrays(p);
      for (std::size_t k = 0; k < arrays.size(); ++k)
        *arrays[k] =
          g.open_dataset(double_fields[k]).read<std::vector<double>>();
      from_unsigned(g.open_dataset("id").read<std::vector<unsigned int>>(),
                    p.id);
      from_unsigned(g.open_dataset("type").read<std::vector<unsigned int>>(),
                    p.type);
      from_unsigned(g.open_dataset("group").read<std::vector<unsigned int>>(),
                    p.group);
      p.n_local = p.size();
    }

    /** The neighbour list and its contact history of a checkpoint. */
    void read_neighbors(dealii::HDF5::File &f, const std::string &file_name,
                        NeighborList &nl)
    {
      auto n = f.open_group("neighbors");
      from_unsigned(n.open_dataset("first").read<std::vector<unsigned int>>(),
                    nl.first);
      if (!nl.first.empty() && nl.first.back() > 0)
        {
          // missing: left empty, found by check_neighbors once the file is
          // closed (an exception while deal.II's File is open aborts)
          if (!has_datasets(file_name,
                            {"neighbors/partner", "neighbors/touching",
                             "neighbors/spring_x", "neighbors/spring_y",
                             "neighbors/spring_z", "neighbors/roll_x",
                             "neighbors/roll_y", "neighbors/roll_z"}))
            return;
          from_unsigned(
            n.open_dataset("partner").read<std::vector<unsigned int>>(),
            nl.partner);
          from_unsigned(
            n.open_dataset("touching").read<std::vector<unsigned int>>(),
            nl.touching);
          for (const auto &[name, v] : history(nl))
            *v = n.open_dataset(name).read<std::vector<double>>();
        }
      else
        nl.partner.clear();
      nl.x0 = n.open_dataset("x0").read<std::vector<double>>();
      nl.y0 = n.open_dataset("y0").read<std::vector<double>>();
      nl.z0 = n.open_dataset("z0").read<std::vector<double>>();
    }
  } // namespace internal

  void read_checkpoint_particles(const std::string &file_name,
                                 ParticleArrays &p, double &time)
  {
    using dealii::HDF5::File;
    internal::require_format(file_name);
    require_datasets(file_name, internal::particle_paths());
    require_attributes(file_name, {"time"});
    ParticleArrays read;
    time = [&] {
      File f(file_name, File::FileAccessMode::open);
      internal::read_particles(f, read);
      return f.get_attribute<double>("time");
    }();
    internal::check_particles(file_name, read);
    p = std::move(read);
  }

  std::string read_checkpoint_inputs(const std::string &file_name)
  {
    internal::require_format(file_name);
    bool found = false;
    return read_string_attribute(file_name, "inputs", found);
  }

  std::vector<std::vector<double>>
  read_checkpoint_motion_states(const std::string &file_name)
  {
    using dealii::HDF5::File;
    internal::require_format(file_name);
    require_attributes(file_name, {"n_groups"});
    bool missing = false;
    auto states = [&] {
      File f(file_name, File::FileAccessMode::open);
      const unsigned int n = f.get_attribute<unsigned int>("n_groups");
      std::vector<std::string> paths;
      for (unsigned int k = 0; k < n && k < 1000; ++k)
        paths.push_back("motion/group " + std::to_string(k) + "/body_state");
      std::vector<std::vector<double>> v;
      missing = n >= 1000 || !has_datasets(file_name, paths);
      if (missing)
        return v; // thrown below, once the file is closed
      auto m = f.open_group("motion");
      for (unsigned int k = 0; k < n; ++k)
        v.push_back(m.open_group("group " + std::to_string(k))
                      .open_dataset("body_state")
                      .read<std::vector<double>>());
      return v;
    }();
    if (missing)
      throw InputError("checkpoint '" + file_name +
                       "' is damaged or incomplete: a motion group's "
                       "body_state is missing.");
    for (const auto &st : states)
      if (st.size() < 8)
        internal::require_size(file_name, "a motion group's body_state",
                               st.size(), 10);
    return states;
  }


  void DemSolver::save_checkpoint(const std::string &file_name) const
  {
    using dealii::HDF5::File;
    const std::string temporary = file_name + ".tmp";
    {
      File f(temporary, File::FileAccessMode::create);
      f.set_attribute("format", std::string("torshear dem checkpoint 1"));
      if (!inputs_record_.empty())
        f.set_attribute("inputs", inputs_record_);
      f.set_attribute("time", time_);
      f.set_attribute("time_step", dt_);
      f.set_attribute("n_steps", static_cast<unsigned int>(n_steps_));
      f.set_attribute("dissipated", dissipated_);
      f.set_attribute("elastic_energy", tally_.elastic_energy);
      f.set_attribute("n_types", materials_.n_types());
      f.set_attribute("n_walls",
                      static_cast<unsigned int>(wall_histories_.size()));
      f.set_attribute("n_groups",
                      static_cast<unsigned int>(motion_groups_.size()));
      f.set_attribute("n_builds", neighbors_.n_builds);

      auto g = f.create_group("particles");
      auto &p = const_cast<ParticleArrays &>(particles_);
      const auto arrays = internal::double_arrays(p);
      for (std::size_t k = 0; k < arrays.size(); ++k)
        {
          auto ds = g.create_dataset<double>(internal::double_fields[k],
                                             {arrays[k]->size()});
          ds.write(*arrays[k]);
          ds.set_attribute("units", std::string(internal::double_units[k]));
        }
      g.write_dataset("id", internal::to_unsigned(p.id));
      g.write_dataset("type", internal::to_unsigned(p.type));
      g.write_dataset("group", internal::to_unsigned(p.group));

      auto n = f.create_group("neighbors");
      n.write_dataset("first", internal::to_unsigned(neighbors_.first));
      if (!neighbors_.partner.empty())
        {
          n.write_dataset("partner", internal::to_unsigned(neighbors_.partner));
          n.write_dataset("touching",
                          internal::to_unsigned(neighbors_.touching));
          for (const auto &[name, v] :
               internal::history(const_cast<NeighborList &>(neighbors_)))
            n.write_dataset(name, *v);
        }
      n.write_dataset("x0", neighbors_.x0);
      n.write_dataset("y0", neighbors_.y0);
      n.write_dataset("z0", neighbors_.z0);

      auto w = f.create_group("walls");
      for (std::size_t k = 0; k < wall_histories_.size(); ++k)
        {
          auto &h = const_cast<WallHistory &>(wall_histories_[k]);
          auto wk = w.create_group("wall " + std::to_string(k));
          for (const auto &[name, v] : internal::history(h))
            wk.write_dataset(name, *v);
          wk.write_dataset("touching", internal::to_unsigned(h.touching));
          if (k < planes_.size())
            wk.write_dataset("point",
                             std::vector<double>{planes_[k].px, planes_[k].py,
                                                 planes_[k].pz});
        }
      auto m = f.create_group("motion");
      for (std::size_t k = 0; k < motion_groups_.size(); ++k)
        {
          const auto &mg = motion_groups_[k];
          auto gk = m.create_group("group " + std::to_string(k));
          gk.write_dataset("member_ids", internal::to_unsigned(mg.member_ids));
          gk.write_dataset("x_ref", mg.x_ref);
          gk.write_dataset("y_ref", mg.y_ref);
          gk.write_dataset("z_ref", mg.z_ref);
          gk.write_dataset("body_state", mg.body_state());
        }
      write_attached_states(f);
    }
    file_checksum::append(temporary);
    std::rename(temporary.c_str(), file_name.c_str());
  }

  void DemSolver::load_checkpoint(const std::string &file_name)
  {
    using dealii::HDF5::File;
    internal::require_format(file_name);
    require_attributes(file_name,
                       {"n_types", "n_walls", "n_groups", "time_step", "time",
                        "n_steps", "dissipated", "elastic_energy", "n_builds"});
    const std::string mismatch = [&] {
      std::string mismatch;
      File probe(file_name, File::FileAccessMode::open);
      if (probe.get_attribute<unsigned int>("n_types") != materials_.n_types())
        mismatch = "number of materials";
      else if (probe.get_attribute<unsigned int>("n_walls") !=
               wall_histories_.size())
        mismatch = "number of walls";
      else if (probe.get_attribute<unsigned int>("n_groups") !=
               motion_groups_.size())
        mismatch = "number of motion groups";
      else if (probe.get_attribute<double>("time_step") != dt_)
        mismatch = "time step";
      return mismatch;
    }(); // closed before any exception leaves this function
    if (!mismatch.empty())
      throw InputError("checkpoint '" + file_name + "' does not match this " +
                       ".prm (" + mismatch + ").");
    require_datasets(file_name, internal::state_paths(wall_histories_.size(),
                                                      planes_.size(),
                                                      motion_groups_.size()));
    read_checkpoint_state(file_name);
    read_attached_states(file_name);
    index_particles();
  }

  void DemSolver::read_checkpoint_state(const std::string &file_name)
  {
    using dealii::HDF5::File;
    // an exception while deal.II's File is open aborts the program: the
    // damage found while reading is thrown once it is closed
    std::string damage;
    {
      File f(file_name, File::FileAccessMode::open);
      time_ = f.get_attribute<double>("time");
      n_steps_ = f.get_attribute<unsigned int>("n_steps");
      dissipated_ = f.get_attribute<double>("dissipated");
      tally_ = ContactTally();
      tally_.elastic_energy = f.get_attribute<double>("elastic_energy");
      neighbors_.n_builds = f.get_attribute<unsigned int>("n_builds");
      internal::read_particles(f, particles_);
      internal::read_neighbors(f, file_name, neighbors_);
      damage = read_wall_and_group_states(f);
    }
    if (!damage.empty())
      throw InputError("checkpoint '" + file_name + "' is damaged: " + damage +
                       ".");
    internal::check_particles(file_name, particles_);
    internal::check_neighbors(file_name, neighbors_, particles_.size());
    for (const auto &h : wall_histories_)
      {
        for (const auto &[name, v] :
             internal::history(const_cast<WallHistory &>(h)))
          internal::require_size(file_name, std::string("a wall's ") + name,
                                 v->size(), particles_.size());
        internal::require_size(file_name, "a wall's touching",
                               h.touching.size(), particles_.size());
      }
    for (const auto &mg : motion_groups_)
      for (const auto *r : {&mg.x_ref, &mg.y_ref, &mg.z_ref})
        if (!r->empty())
          internal::require_size(file_name, "a motion group's reference",
                                 r->size(), mg.member_ids.size());
  }

  std::string DemSolver::read_wall_and_group_states(dealii::HDF5::File &f)
  {
    std::string damage;
    auto w = f.open_group("walls");
    for (std::size_t k = 0; k < wall_histories_.size(); ++k)
      {
        auto &h = wall_histories_[k];
        auto wk = w.open_group("wall " + std::to_string(k));
        for (const auto &[name, v] : internal::history(h))
          *v = wk.open_dataset(name).read<std::vector<double>>();
        internal::from_unsigned(
          wk.open_dataset("touching").read<std::vector<unsigned int>>(),
          h.touching);
        if (k < planes_.size())
          {
            const auto pt =
              wk.open_dataset("point").read<std::vector<double>>();
            if (pt.size() == 3)
              {
                planes_[k].px = pt[0];
                planes_[k].py = pt[1];
                planes_[k].pz = pt[2];
              }
            else
              damage = "a plane's point has " + std::to_string(pt.size()) +
                       " entries, not 3";
          }
      }
    auto m = f.open_group("motion");
    for (std::size_t k = 0; k < motion_groups_.size(); ++k)
      {
        auto &mg = motion_groups_[k];
        auto gk = m.open_group("group " + std::to_string(k));
        internal::from_unsigned(
          gk.open_dataset("member_ids").read<std::vector<unsigned int>>(),
          mg.member_ids);
        mg.x_ref = gk.open_dataset("x_ref").read<std::vector<double>>();
        mg.y_ref = gk.open_dataset("y_ref").read<std::vector<double>>();
        mg.z_ref = gk.open_dataset("z_ref").read<std::vector<double>>();
        const auto state =
          gk.open_dataset("body_state").read<std::vector<double>>();
        if (state.size() >= 8)
          mg.set_body_state(state);
        else
          damage = "a motion group's body_state has " +
                   std::to_string(state.size()) + " entries, not 10";
      }
    return damage;
  }
} // namespace torshear::dem
