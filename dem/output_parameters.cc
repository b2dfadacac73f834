#include "common/default_text.h"
#include "dem/wall_motion_parameters.h"

#include <deal.II/base/utilities.h>

namespace torshear::dem::internal
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;

  void declare_output(dealii::ParameterHandler &prm)
  {
    const DemParameters d;
    prm.enter_subsection("output");
    prm.declare_entry("directory", default_text(d.output_directory),
                      dealii::Patterns::Anything(),
                      "Output directory, relative to the working "
                      "directory [-].");
    prm.declare_entry("interval", default_text(d.output_interval),
                      Double(1.0e-12, 1.0e6),
                      "Simulated time between two output rows [s]. Range "
                      "[1e-12, 1e6].");
    prm.declare_entry("tracked particles", "", List(Integer(0)),
                      "Global ids (0-based row of the input) whose time "
                      "series are written [-].");
    prm.declare_entry("progress interval", default_text(d.progress_interval),
                      Double(0.0, 1.0e6),
                      "Wall-clock time between progress lines [s].");
    prm.declare_entry("snapshot interval", default_text(d.snapshot_interval),
                      Double(0.0, 1.0e6),
                      "Simulated time between HDF5 snapshots of particles "
                      "and contact network, indexed by snapshots.xmf "
                      "(ParaView); 0: none [s]. Range [0, 1e6].");
    prm.declare_entry("checkpoint interval",
                      default_text(d.checkpoint_interval), Double(0.0, 1.0e6),
                      "Simulated time between checkpoints written to "
                      "checkpoint.h5 in the output directory (temporary "
                      "name, then renamed); 0: none [s]. Range [0, 1e6].");
    prm.leave_subsection();

    prm.enter_subsection("watchdog");
    prm.declare_entry("overlap limit", default_text(d.overlap_limit),
                      Double(1.0e-6, 1.0),
                      "The run stops (exit 3) when a particle-particle "
                      "overlap exceeds this fraction of the smaller radius "
                      "[-]. Range [1e-6, 1].");
    prm.declare_entry("domain min", default_text(d.domain_min),
                      List(Double(), 3, 3),
                      "Lower corner of the box a particle centre may not "
                      "leave (exit 3) [m].");
    prm.declare_entry("domain max", default_text(d.domain_max),
                      List(Double(), 3, 3),
                      "Upper corner of that box [m]; above 'domain min'.");
    prm.declare_entry("kinetic energy factor", default_text(d.energy_factor),
                      Double(0.0, 1.0e12),
                      "The run stops (exit 3) when, while nothing drives the "
                      "particles, their kinetic energy grows by more than "
                      "this factor within one window and the total energy "
                      "grows with it (energy from nothing: an unstable "
                      "step); 0: off [-]. Range 0 or (1, 1e12].");
    prm.declare_entry("kinetic energy window", default_text(d.energy_window),
                      Double(1.0e-9, 1.0e6),
                      "Simulated time between two readings of that "
                      "watchdog [s]. Range [1e-9, 1e6].");
    prm.leave_subsection();
  }

  void parse_output(dealii::ParameterHandler &prm, DemParameters &p)
  {
    prm.enter_subsection("output");
    p.output_directory = prm.get("directory");
    p.output_interval = prm.get_double("interval");
    p.tracked_ids.clear();
    for (const auto &s :
         dealii::Utilities::split_string_list(prm.get("tracked particles"),
                                              ','))
      p.tracked_ids.push_back(
        static_cast<std::uint64_t>(dealii::Utilities::string_to_int(s)));
    p.progress_interval = prm.get_double("progress interval");
    p.checkpoint_interval = prm.get_double("checkpoint interval");
    p.snapshot_interval = prm.get_double("snapshot interval");
    prm.leave_subsection();
    prm.enter_subsection("watchdog");
    p.overlap_limit = prm.get_double("overlap limit");
    p.domain_min = internal::vector3(prm.get("domain min"));
    p.domain_max = internal::vector3(prm.get("domain max"));
    p.energy_factor = prm.get_double("kinetic energy factor");
    p.energy_window = prm.get_double("kinetic energy window");
    prm.leave_subsection();
  }
} // namespace torshear::dem::internal
