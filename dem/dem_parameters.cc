#include "dem/dem_parameters.h"

#include "common/default_text.h"

#include "common/errors.h"
#include "dem/particle_grading.h"
#include "dem/wall_motion_parameters.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace torshear::dem
{
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  namespace internal
  {
    std::array<double, 3> vector3(const std::string &text)
    {
      const auto parts = dealii::Utilities::split_string_list(text, ',');
      std::array<double, 3> v{{0.0, 0.0, 0.0}};
      for (unsigned int d = 0; d < 3 && d < parts.size(); ++d)
        v[d] = dealii::Utilities::string_to_double(parts[d]);
      return v;
    }

    const auto vector_pattern = List(Double(), 3, 3);

    void declare_material(dealii::ParameterHandler &prm)
    {
      const Material d;
      prm.declare_entry("name", default_text(d.name),
                        dealii::Patterns::Anything(),
                        "Name used to refer to this material [-].");
      prm.declare_entry("young modulus", default_text(d.young_modulus),
                        Double(1.0e3, 1.0e30),
                        "Young modulus E [Pa]. Range [1e3, 1e30]; use 1e30 "
                        "for a rigid wall.");
      prm.declare_entry("poisson ratio", default_text(d.poisson_ratio),
                        Double(0.0, 0.49),
                        "Poisson ratio nu [-]. Range [0, 0.49].");
      prm.declare_entry("density", default_text(d.density), Double(1.0, 1.0e30),
                        "Density rho [kg/m^3]. Range [1, 1e30].");
      prm.declare_entry("restitution", default_text(d.restitution),
                        Double(0.01, 1.0),
                        "Coefficient of restitution e [-]; a pair takes the "
                        "smaller value of its two materials. Range [0.01, 1].");
      prm.declare_entry("friction", default_text(d.friction), Double(0.0, 2.0),
                        "Sliding friction coefficient mu [-]; a pair takes "
                        "the smaller value. Range [0, 2].");
      prm.declare_entry("rolling friction", default_text(d.rolling_friction),
                        Double(0.0, 1.0),
                        "Rolling friction coefficient mu_r [-] (used by the "
                        "epsd rolling model). Range [0, 1].");
    }
    void declare_simulation(dealii::ParameterHandler &prm)
    {
      const DemParameters d;
      prm.enter_subsection("simulation");
      prm.declare_entry("end time", default_text(d.end_time),
                        Double(0.0, 1.0e6),
                        "Simulated time at which the run stops [s]. "
                        "Range [0, 1e6].");
      prm.declare_entry("time step", default_text(d.time_step),
                        Double(0.0, 1.0),
                        "Time step [s]; 0 selects 'time step fraction' of the "
                        "Rayleigh time step of the smallest particle. Range "
                        "[0, 1]; refused above 0.3 Rayleigh or 0.2 Hertz "
                        "contact times.");
      prm.declare_entry("time step fraction",
                        default_text(d.time_step_fraction), Double(1.0e-4, 0.3),
                        "Time step as a fraction of the Rayleigh time step "
                        "[-]. Range [1e-4, 0.3].");
      prm.declare_entry("threads", default_text(d.n_threads), Integer(0, 256),
                        "Number of threads; 0 uses all cores [-]. Range "
                        "[0, 256]. The results do not depend on it (see "
                        "'force partitions').");
      prm.declare_entry("force partitions", default_text(d.n_force_partitions),
                        Integer(1, 256),
                        "Blocks of particles whose contact forces are summed "
                        "separately and then in block order [-]. The results "
                        "are bitwise the same for any number of threads at "
                        "a given value; another value sums in another order "
                        "(another realisation of the same run, round-off "
                        "apart at first). At most this many threads share "
                        "the contact loops. Range [1, 256].");
      prm.declare_entry("gravity", default_text(d.gravity),
                        internal::vector_pattern,
                        "Gravitational acceleration g_x, g_y, g_z [m/s^2].");
      prm.declare_entry("neighbor skin", default_text(d.skin), Double(0.0, 1.0),
                        "Verlet list skin [m]; the list is rebuilt when a "
                        "particle moved more than half of it. Range [0, 1].");
      prm.leave_subsection();
    }

    void declare_particles(dealii::ParameterHandler &prm)
    {
      const DemParameters d;
      prm.enter_subsection("particles");
      prm.declare_entry("source",
                        keyword_of(particle_source_keywords,
                                   DemParameters().particle_source),
                        Selection(selection_pattern(particle_source_keywords)),
                        "Where the particles come from [-]: insert (random "
                        "non-overlapping placement) or csv.");
      prm.declare_entry("csv file", default_text(d.csv_file),
                        dealii::Patterns::Anything(),
                        "CSV with header x,y,z,vx,vy,vz,wx,wy,wz,radius,"
                        "material (SI units, material by name), relative to "
                        "the .prm file.");
      prm.enter_subsection("insertion");
      prm.declare_entry("number of particles",
                        default_text(d.insertion.n_particles),
                        Integer(1, 100000000),
                        "Number of spheres [-]. Range [1, 1e8].");
      prm.declare_entry("radius min", default_text(d.insertion.radius_min),
                        Double(1.0e-7, 1.0),
                        "Smallest radius [m]; radii are uniform in "
                        "[min, max]. Range [1e-7, 1].");
      prm.declare_entry("radius max", default_text(d.insertion.radius_max),
                        Double(1.0e-7, 1.0),
                        "Largest radius [m]. Range [1e-7, 1].");
      prm.declare_entry("material", default_text(d.insertion.material),
                        dealii::Patterns::Anything(),
                        "Material name of the inserted spheres [-].");
      prm.declare_entry("region",
                        keyword_of(insertion_region_keywords,
                                   DemParameters::Insertion().region),
                        Selection(selection_pattern(insertion_region_keywords)),
                        "Insertion region [-]: box or vertical cylinder "
                        "about the z axis.");
      prm.declare_entry("box min", default_text(d.insertion.box_min),
                        internal::vector_pattern,
                        "Lower corner of the box [m].");
      prm.declare_entry("box max", default_text(d.insertion.box_max),
                        internal::vector_pattern,
                        "Upper corner of the box [m].");
      prm.declare_entry("cylinder radius",
                        default_text(d.insertion.cylinder_radius),
                        Double(1.0e-6, 1.0e3),
                        "Radius of the cylindrical region [m].");
      prm.declare_entry("cylinder z min",
                        default_text(d.insertion.cylinder_z_min), Double(),
                        "Bottom of the cylindrical region [m].");
      prm.declare_entry("cylinder z max",
                        default_text(d.insertion.cylinder_z_max), Double(),
                        "Top of the cylindrical region [m].");
      prm.declare_entry("velocity", default_text(d.insertion.velocity),
                        internal::vector_pattern,
                        "Initial velocity of every sphere [m/s].");
      prm.declare_entry("seed", default_text(d.insertion.seed), Integer(0),
                        "Random seed [-]; the same seed gives the same "
                        "particles.");
      prm.declare_entry("grading", default_text(d.insertion.grading),
                        dealii::Patterns::Anything(),
                        "Grading by mass: 'd_min d_max mass_fraction; ...' "
                        "(m, m, -), diameters uniform in each range; "
                        "fractions must sum to 1. Empty: radii uniform in "
                        "[radius min, radius max].");
      prm.declare_entry("target void ratio",
                        default_text(d.insertion.target_void_ratio),
                        Double(0.0, 3.0),
                        "If > 0, the number of particles is the one that "
                        "fills the cylinder region up to 'target height' at "
                        "this void ratio [-]. Range {0} or [0.35, 3].");
      prm.declare_entry("target height",
                        default_text(d.insertion.target_height),
                        Double(1e-6, 100.0),
                        "Height of the settled specimen for 'target void "
                        "ratio' [m]. Range [1e-6, 100].");
      prm.leave_subsection();
      prm.leave_subsection();
    }

    void parse_particles(dealii::ParameterHandler &prm, DemParameters &p)
    {
      prm.enter_subsection("particles");
      p.particle_source =
        from_keyword(particle_source_keywords, prm.get("source"),
                     "dem/particles/source");
      p.csv_file = prm.get("csv file");
      prm.enter_subsection("insertion");
      p.insertion.n_particles =
        static_cast<unsigned int>(prm.get_integer("number of particles"));
      p.insertion.radius_min = prm.get_double("radius min");
      p.insertion.radius_max = prm.get_double("radius max");
      p.insertion.material = prm.get("material");
      p.insertion.region =
        from_keyword(insertion_region_keywords, prm.get("region"),
                     "dem/particles/insertion/region");
      p.insertion.box_min = internal::vector3(prm.get("box min"));
      p.insertion.box_max = internal::vector3(prm.get("box max"));
      p.insertion.cylinder_radius = prm.get_double("cylinder radius");
      p.insertion.cylinder_z_min = prm.get_double("cylinder z min");
      p.insertion.cylinder_z_max = prm.get_double("cylinder z max");
      p.insertion.velocity = internal::vector3(prm.get("velocity"));
      p.insertion.seed = static_cast<std::uint64_t>(prm.get_integer("seed"));
      p.insertion.grading = prm.get("grading");
      p.insertion.target_void_ratio = prm.get_double("target void ratio");
      p.insertion.target_height = prm.get_double("target height");
      prm.leave_subsection();
      prm.leave_subsection();
    }
  } // namespace internal

  void DemParameters::declare(dealii::ParameterHandler &prm)
  {
    const DemParameters d;
    prm.enter_subsection("dem");
    {
      internal::declare_simulation(prm);

      prm.enter_subsection("materials");
      prm.declare_entry("number of materials", "1", Integer(1, max_materials),
                        "Number of 'material k' subsections used [-]. Range "
                        "[1, 8].");
      for (unsigned int k = 0; k < max_materials; ++k)
        {
          prm.enter_subsection("material " + std::to_string(k));
          internal::declare_material(prm);
          prm.leave_subsection();
        }
      prm.leave_subsection();

      prm.enter_subsection("contact");
      prm.declare_entry("normal model", default_text(d.law.normal),
                        Selection("hertz"), "Normal force model [-]: hertz.");
      prm.declare_entry("damping model", default_text(d.law.damping),
                        Selection("viscoelastic|none"),
                        "Contact dashpots [-]: viscoelastic (LIGGGHTS' "
                        "restitution-based Hertz damping) or none.");
      prm.declare_entry("tangential model", default_text(d.law.tangential),
                        Selection("mindlin|mindlin_incremental|none"),
                        "Tangential force model [-]: mindlin (no-slip spring "
                        "on the total displacement with the current "
                        "stiffness, Coulomb limit; LIGGGHTS), "
                        "mindlin_incremental (force updated by k_t d xi; "
                        "YADE, Kratos) or none.");
      prm.declare_entry("rolling model", default_text(d.law.rolling),
                        Selection("none|epsd"),
                        "Rolling resistance [-]: none or epsd "
                        "(elastic-plastic spring).");
      prm.declare_entry("allow tension", default_text(d.allow_tension), Bool(),
                        "Let the damped normal force become attractive while "
                        "the spheres overlap (LIGGGHTS default, "
                        "limitForce off) [-].");
      prm.declare_entry("tangential damping",
                        default_text(d.tangential_damping), Bool(),
                        "Add the tangential dashpot while sticking "
                        "(LIGGGHTS default tangential_damping on) [-].");
      prm.leave_subsection();

      internal::declare_walls(prm);

      internal::declare_particles(prm);

      internal::declare_motion(prm);

      internal::declare_output(prm);
    }
    prm.leave_subsection();
  }

  void DemParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("dem");
    {
      prm.enter_subsection("simulation");
      end_time = prm.get_double("end time");
      time_step = prm.get_double("time step");
      time_step_fraction = prm.get_double("time step fraction");
      n_threads = static_cast<unsigned int>(prm.get_integer("threads"));
      n_force_partitions =
        static_cast<unsigned int>(prm.get_integer("force partitions"));
      gravity = internal::vector3(prm.get("gravity"));
      skin = prm.get_double("neighbor skin");
      prm.leave_subsection();

      prm.enter_subsection("materials");
      const unsigned int n_materials =
        static_cast<unsigned int>(prm.get_integer("number of materials"));
      materials.clear();
      for (unsigned int k = 0; k < n_materials; ++k)
        {
          prm.enter_subsection("material " + std::to_string(k));
          Material m;
          m.name = prm.get("name");
          m.young_modulus = prm.get_double("young modulus");
          m.poisson_ratio = prm.get_double("poisson ratio");
          m.density = prm.get_double("density");
          m.restitution = prm.get_double("restitution");
          m.friction = prm.get_double("friction");
          m.rolling_friction = prm.get_double("rolling friction");
          materials.push_back(m);
          prm.leave_subsection();
        }
      prm.leave_subsection();

      prm.enter_subsection("contact");
      law.normal = prm.get("normal model");
      law.damping = prm.get("damping model");
      law.tangential = prm.get("tangential model");
      law.rolling = prm.get("rolling model");
      allow_tension = prm.get_bool("allow tension");
      tangential_damping = prm.get_bool("tangential damping");
      prm.leave_subsection();

      internal::parse_walls(prm, planes, cylinders);

      internal::parse_particles(prm, *this);

      internal::parse_motion(prm, motion_groups);

      internal::parse_output(prm, *this);
    }
    prm.leave_subsection();
  }

  namespace
  {
    /** The insertion's grading, sizes and region (names checked before). */
    void validate_insertion(const DemParameters::Insertion &insertion)
    {
      if (!insertion.grading.empty())
        {
          const auto g =
            parse_grading(insertion.grading, "dem/particles/insertion/grading");
          double d_max = 0.0;
          for (const auto &r : g)
            d_max = std::max(d_max, r.diameter_max);
          if (insertion.target_void_ratio > 0.0)
            count_for_void_ratio(g, insertion.target_void_ratio, 1.0,
                                 "dem/particles/insertion/target void ratio");
          if (insertion.region == InsertionRegion::cylinder &&
              insertion.cylinder_radius < 0.5 * d_max)
            throw InputError("'dem/particles/insertion/cylinder radius' is "
                             "smaller than the largest particle radius of "
                             "the grading.");
        }
      if (insertion.radius_max < insertion.radius_min)
        throw InputError(
          out_of_range_message("dem/particles/insertion/radius max",
                               std::to_string(insertion.radius_max), "m",
                               "[radius min, 1] = [" +
                                 std::to_string(insertion.radius_min) +
                                 ", 1]"));
      for (unsigned int d = 0; d < 3; ++d)
        if (insertion.region == InsertionRegion::box &&
            insertion.box_max[d] - insertion.box_min[d] <
              2.0 * insertion.radius_max)
          throw InputError(
            "'dem/particles/insertion/box max' must exceed 'box min' by at "
            "least one diameter (" +
            std::to_string(2.0 * insertion.radius_max) +
            " m) in every direction.");
      if (insertion.region == InsertionRegion::cylinder &&
          (insertion.cylinder_radius < insertion.radius_max ||
           insertion.cylinder_z_max - insertion.cylinder_z_min <
             2.0 * insertion.radius_max))
        throw InputError("'dem/particles/insertion/cylinder radius' and the "
                         "z range must hold at least one sphere of radius "
                         "'radius max' = " +
                         std::to_string(insertion.radius_max) + " m.");
    }
  } // namespace

  void DemParameters::validate() const
  {
    for (unsigned int k = 0; k < 3; ++k)
      if (!(domain_min[k] < domain_max[k]))
        throw InputError("'dem/watchdog/domain max' must be above "
                         "'dem/watchdog/domain min' in every coordinate; "
                         "coordinate " +
                         std::to_string(k) + ": " +
                         default_text(domain_min[k]) +
                         " >= " + default_text(domain_max[k]) + " m.");
    if (energy_factor != 0.0 && !(energy_factor > 1.0))
      throw InputError("'dem/watchdog/kinetic energy factor' = " +
                       default_text(energy_factor) +
                       " is outside the allowed range: 0 (off) or above 1.");
    std::set<std::string> names;
    for (unsigned int k = 0; k < materials.size(); ++k)
      if (!names.insert(materials[k].name).second)
        throw InputError("'dem/materials/material " + std::to_string(k) +
                         "/name' = " + materials[k].name +
                         " repeats an earlier material name; names must be "
                         "unique.");
    auto check_material = [&](const std::string &name,
                              const std::string &path) {
      if (names.count(name) == 0)
        {
          std::string known;
          for (const auto &n : names)
            known += (known.empty() ? "" : ", ") + n;
          throw InputError("'" + path + "' = " + name +
                           " names no declared material; declared: {" + known +
                           "}.");
        }
    };
    for (unsigned int k = 0; k < planes.size(); ++k)
      {
        const std::string path = "dem/walls/plane " + std::to_string(k);
        check_material(planes[k].material, path + "/material");
        const auto &w = planes[k].wall;
        if (w.nx * w.nx + w.ny * w.ny + w.nz * w.nz == 0.0)
          throw InputError("'" + path +
                           "/normal' = 0, 0, 0 [-] must be a non-zero vector.");
      }
    for (unsigned int k = 0; k < cylinders.size(); ++k)
      {
        const std::string path = "dem/walls/cylinder " + std::to_string(k);
        check_material(cylinders[k].material, path + "/material");
        if (cylinders[k].wall.z_max <= cylinders[k].wall.z_min)
          throw InputError(out_of_range_message(
            path + "/z max", std::to_string(cylinders[k].wall.z_max), "m",
            "(z min, inf) = (" + std::to_string(cylinders[k].wall.z_min) +
              ", inf)"));
      }
    if (particle_source == ParticleSource::csv)
      {
        if (csv_file.empty())
          throw InputError("'dem/particles/csv file' is empty but "
                           "'dem/particles/source' = csv needs a file.");
      }
    else
      {
        check_material(insertion.material, "dem/particles/insertion/material");
        validate_insertion(insertion);
      }
    for (unsigned int k = 0; k < motion_groups.size(); ++k)
      if (motion_groups[k].id_max < motion_groups[k].id_min)
        throw InputError(out_of_range_message(
          "dem/motion/group " + std::to_string(k) + "/id max",
          std::to_string(motion_groups[k].id_max), "-",
          "[id min, inf) = [" + std::to_string(motion_groups[k].id_min) +
            ", inf)"));
  }

  void read_parameter_file(const std::string &file_name,
                           dealii::ParameterHandler &prm)
  {
    std::ifstream probe(file_name);
    if (!probe)
      throw InputError("cannot open the parameter file '" + file_name + "'.");
    try
      {
        prm.parse_input(file_name, "", false, false);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info(info);
        throw InputError("in parameter file '" + file_name +
                         "': " + info.str());
      }
  }
} // namespace torshear::dem
