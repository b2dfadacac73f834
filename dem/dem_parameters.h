#ifndef TORSHEAR_DEM_DEM_PARAMETERS_H
#define TORSHEAR_DEM_DEM_PARAMETERS_H

#include "common/errors.h"
#include "common/keywords.h"
#include "dem/contact_law_registry.h"
#include "dem/material_table.h"
#include "dem/motion_group.h"
#include "dem/walls/wall_cylinder.h"
#include "dem/walls/wall_plane.h"

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace torshear::dem
{
  /** Fixed maximum counts of the repeated .prm groups. */
  constexpr unsigned int max_materials = 8;
  constexpr unsigned int max_planes = 6;
  constexpr unsigned int max_cylinders = 2;
  constexpr unsigned int max_motion_groups = 4;

  /** @brief Where a run's particles come from ('dem/particles/source'). */
  enum class ParticleSource
  {
    insert, ///< random non-overlapping placement
    csv     ///< a particle CSV file
  };
  constexpr KeywordTable<ParticleSource, 2> particle_source_keywords{
    {{ParticleSource::insert, "insert"}, {ParticleSource::csv, "csv"}}};

  /** @brief The insertion region ('dem/particles/insertion/region'). */
  enum class InsertionRegion
  {
    box,     ///< an axis-aligned box
    cylinder ///< a vertical cylinder about the z axis
  };
  constexpr KeywordTable<InsertionRegion, 2> insertion_region_keywords{
    {{InsertionRegion::box, "box"}, {InsertionRegion::cylinder, "cylinder"}}};

  /**
   * @brief Every input of a DEM run ('dem' subsection of the .prm),
   * declared with default, bounded pattern, unit and range
   * (docs/parameters/dem.md).
   */
  struct DemParameters
  {
    // subsection simulation
    double end_time = 0.1;               ///< [s]
    double time_step = 0.0;              ///< [s], 0: fraction x Rayleigh
    double time_step_fraction = 0.1;     ///< of the Rayleigh step [-]
    unsigned int n_threads = 0;          ///< 0: all cores
    unsigned int n_force_partitions = 2; ///< blocks of the force sums
    std::array<double, 3> gravity{{0.0, 0.0, -9.81}}; ///< [m/s^2]
    double skin = 4.0e-4; ///< neighbour list skin [m]

    // subsection materials
    std::vector<Material> materials;

    // subsection contact
    LawChoice law;
    bool allow_tension = true;      ///< LIGGGHTS default (no limitForce)
    bool tangential_damping = true; ///< LIGGGHTS default

    // subsection walls
    struct PlaneSpec
    {
      WallPlane wall;
      std::string material = "glass";
    };
    struct CylinderSpec
    {
      WallCylinder wall;
      std::string material = "glass";
    };
    std::vector<PlaneSpec> planes;
    std::vector<CylinderSpec> cylinders;

    // subsection particles
    ParticleSource particle_source = ParticleSource::insert;
    std::string csv_file; ///< relative to the .prm file
    struct Insertion
    {
      unsigned int n_particles = 100;
      double radius_min = 1.5e-3, radius_max = 1.5e-3; ///< [m]
      std::string material = "glass";
      InsertionRegion region = InsertionRegion::box;
      std::array<double, 3> box_min{{-0.02, -0.02, 0.0}};
      std::array<double, 3> box_max{{0.02, 0.02, 0.04}};
      double cylinder_radius = 0.025;                    ///< [m]
      double cylinder_z_min = 0.0, cylinder_z_max = 0.1; ///< [m]
      std::array<double, 3> velocity{{0.0, 0.0, 0.0}};   ///< [m/s]
      std::uint64_t seed = 1;
      /// "d_min d_max mass_fraction; ..." [m, m, -]; empty: radii uniform
      /// in [radius min, radius max]
      std::string grading;
      double target_void_ratio = 0.0; ///< > 0: count from e and height [-]
      double target_height = 0.1;     ///< height of the settled specimen [m]
    } insertion;

    // subsection motion
    struct MotionSpec
    {
      MotionGroup motion;
      std::uint64_t id_min = 0, id_max = 0;
      double z_min = -1.0e9, z_max = 1.0e9;
      /// explicit members by global id (set by drivers, not by the .prm);
      /// if not empty the id and z ranges are ignored
      std::vector<std::uint64_t> member_ids;
    };
    std::vector<MotionSpec> motion_groups;

    // subsection output
    std::string output_directory = "output";
    double output_interval = 1.0e-3; ///< [s]
    std::vector<std::uint64_t> tracked_ids;
    double progress_interval = 2.0;   ///< wall-clock seconds [s]
    double checkpoint_interval = 0.0; ///< simulated time, 0: none [s]
    double snapshot_interval = 0.0;   ///< HDF5 + XDMF, 0: none [s]

    // subsection watchdog (docs/theory/checkpoint.md, "Watchdogs")
    double overlap_limit = 1.0; ///< stop above delta / min(r_i, r_j) [-]
    std::array<double, 3> domain_min{{-100.0, -100.0, -100.0}}; ///< [m]
    std::array<double, 3> domain_max{{100.0, 100.0, 100.0}};    ///< [m]
    /// stop when the kinetic energy grows by more than this factor within a
    /// window while nothing drives the particles; 0: off [-]
    double energy_factor = 10.0;
    double energy_window = 1.0e-3; ///< simulated time between readings [s]

    /** Directory of the .prm file; relative paths are resolved from it. */
    std::string input_directory = ".";

    static void declare(dealii::ParameterHandler &prm);
    void parse(dealii::ParameterHandler &prm);
    /** @brief Cross-entry checks; throws InputError naming the path. */
    void validate() const;
  };

  /**
   * @brief Parses a .prm file into p (declare + parse + validate); every
   * failure becomes an InputError naming file, line, entry and pattern.
   */
  void read_parameter_file(const std::string &file_name,
                           dealii::ParameterHandler &prm);

  /**
   * @brief Runs `parse` (the get_* calls of a module's parse()) with
   * deal.II's conversion errors turned into an InputError naming the file,
   * the entry and its value: a value its pattern accepts may still not
   * convert (1e-320 passes Patterns::Double, get_double refuses it).
   */
  template <class F>
  void parse_entries(const std::string &file_name, F &&parse)
  {
    try
      {
        parse();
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

#endif
