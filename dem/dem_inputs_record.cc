#include "dem/dem_inputs_record.h"

#include "common/errors.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace torshear::dem
{
  namespace
  {
    std::vector<double> list(const std::array<double, 3> &a)
    {
      return {a[0], a[1], a[2]};
    }

    void add_materials(const DemParameters &p, InputsRecord &r)
    {
      const std::string m = "dem/materials/";
      r.add(m + "number of materials",
            static_cast<unsigned long>(p.materials.size()));
      for (std::size_t k = 0; k < p.materials.size(); ++k)
        {
          const Material &a = p.materials[k];
          const std::string s = m + "material " + std::to_string(k) + "/";
          r.add(s + "name", a.name);
          r.add(s + "young modulus", a.young_modulus);
          r.add(s + "poisson ratio", a.poisson_ratio);
          r.add(s + "density", a.density);
          r.add(s + "restitution", a.restitution);
          r.add(s + "friction", a.friction);
          r.add(s + "rolling friction", a.rolling_friction);
        }
    }

    void add_walls(const DemParameters &p, InputsRecord &r)
    {
      const std::string w = "dem/walls/";
      r.add(w + "number of planes",
            static_cast<unsigned long>(p.planes.size()));
      for (std::size_t k = 0; k < p.planes.size(); ++k)
        {
          const WallPlane &a = p.planes[k].wall;
          const std::string s = w + "plane " + std::to_string(k) + "/";
          r.add(s + "material", p.planes[k].material);
          r.add(s + "point", std::vector<double>{a.px, a.py, a.pz});
          r.add(s + "normal", std::vector<double>{a.nx, a.ny, a.nz});
          r.add(s + "velocity", std::vector<double>{a.vx, a.vy, a.vz});
        }
      r.add(w + "number of cylinders",
            static_cast<unsigned long>(p.cylinders.size()));
      for (std::size_t k = 0; k < p.cylinders.size(); ++k)
        {
          const WallCylinder &a = p.cylinders[k].wall;
          const std::string s = w + "cylinder " + std::to_string(k) + "/";
          r.add(s + "material", p.cylinders[k].material);
          r.add(s + "axis point", std::vector<double>{a.cx, a.cy});
          r.add(s + "radius", a.radius);
          r.add(s + "z min", a.z_min);
          r.add(s + "z max", a.z_max);
          r.add(s + "angular velocity", a.angular_velocity);
        }
    }

    void add_particles(const DemParameters &p, InputsRecord &r)
    {
      const std::string s = "dem/particles/";
      r.add(s + "source",
            keyword_of(particle_source_keywords, p.particle_source));
      if (p.particle_source == ParticleSource::csv)
        {
          const std::string file =
            (std::filesystem::path(p.input_directory) / p.csv_file)
              .lexically_normal()
              .string();
          r.add(s + "csv file", p.csv_file);
          r.add(s + "csv file (bytes hash)", file_hash(file));
          return;
        }
      const DemParameters::Insertion &i = p.insertion;
      const std::string n = s + "insertion/";
      r.add(n + "number of particles", i.n_particles);
      r.add(n + "radius min", i.radius_min);
      r.add(n + "radius max", i.radius_max);
      r.add(n + "material", i.material);
      r.add(n + "region", keyword_of(insertion_region_keywords, i.region));
      r.add(n + "box min", list(i.box_min));
      r.add(n + "box max", list(i.box_max));
      r.add(n + "cylinder radius", i.cylinder_radius);
      r.add(n + "cylinder z min", i.cylinder_z_min);
      r.add(n + "cylinder z max", i.cylinder_z_max);
      r.add(n + "velocity", list(i.velocity));
      r.add(n + "seed", static_cast<unsigned long>(i.seed));
      r.add(n + "grading", i.grading);
      r.add(n + "target void ratio", i.target_void_ratio);
      r.add(n + "target height", i.target_height);
    }
  } // namespace

  InputsRecord dem_inputs_record(const DemParameters &p)
  {
    InputsRecord r;
    const std::string s = "dem/simulation/";
    r.add(s + "time step", p.time_step);
    r.add(s + "time step fraction", p.time_step_fraction);
    r.add(s + "force partitions", p.n_force_partitions);
    r.add(s + "gravity", list(p.gravity));
    r.add(s + "neighbor skin", p.skin);
    add_materials(p, r);
    const std::string c = "dem/contact/";
    r.add(c + "normal model", p.law.normal);
    r.add(c + "damping model", p.law.damping);
    r.add(c + "tangential model", p.law.tangential);
    r.add(c + "rolling model", p.law.rolling);
    r.add(c + "allow tension", p.allow_tension);
    r.add(c + "tangential damping", p.tangential_damping);
    add_walls(p, r);
    add_particles(p, r);
    return r;
  }

  std::string file_hash(const std::string &file_name)
  {
    std::ifstream in(file_name, std::ios::binary);
    if (!in)
      throw InputError("cannot read '" + file_name + "' to record its hash.");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return text_hash(bytes.str()); // the one FNV-1a of common/inputs_record
  }
} // namespace torshear::dem
