#include "dem/specimen/stage_record.h"

#include "common/csv_table.h"
#include "common/errors.h"
#include "dem/specimen/builder.h"

#include <filesystem>
#include <sstream>

namespace torshear::dem
{
  namespace
  {
    const char *stage_header =
      "# stage,simulated time [s],steps [-],wall-clock of the stepping [s],"
      "at rest [-],rms speed [m/s],particles [-],soil particles [-],height "
      "H [m],void ratio pi R^2 H / V_s - 1 [-],core void ratio 0.2-0.8 H "
      "[-],soil coordination [-],strip-averaged mean stress [Pa],upward "
      "force on cap and band from the soil [N],from the membrane [N],outward "
      "force on the tethered membrane from the soil [N],from membrane "
      "spheres [N],lateral pressure of the soil on the membrane [Pa]\n"
      "stage,time,steps,wall_seconds,at_rest,rms_speed,particles,soil,height,"
      "void_ratio,void_ratio_core,coordination,strip_mean_stress,"
      "cap_force_soil,cap_force_membrane,membrane_force_soil,"
      "membrane_force_membrane,lateral_pressure\n";

    /** A whole number of a cell: InputError unless it is one. */
    unsigned long whole_number(const CsvTable &t, const std::size_t row,
                               const std::string &name)
    {
      const double v = t.number(row, name);
      if (!(v >= 0.0) ||
          v != static_cast<double>(static_cast<unsigned long>(v)))
        throw InputError(t.where(row) + ": column '" + name + "': '" +
                         t.text(row, name) + "' is not a whole number.");
      return static_cast<unsigned long>(v);
    }
  } // namespace

  std::string stage_record_csv(const StageRecord &s)
  {
    std::ostringstream o;
    o.precision(6);
    o << s.stage << ',' << s.time << ',' << s.steps << ',' << s.wall_seconds
      << ',' << (s.at_rest ? 1 : 0) << ',' << s.rms_speed << ',' << s.particles
      << ',' << s.soil << ',' << s.height << ',' << s.void_ratio << ','
      << s.void_ratio_core << ',' << s.coordination << ','
      << s.strip_mean_stress << ',' << s.cap_force_soil << ','
      << s.cap_force_membrane << ',' << s.membrane_force_soil << ','
      << s.membrane_force_membrane << ',' << s.lateral_pressure;
    return std::string(stage_header) + o.str() + "\n";
  }

  StageRecord read_stage_record(const std::string &file)
  {
    const CsvTable t = CsvTable::read(file);
    if (t.n_rows() == 0)
      throw InputError(file + ": no row after the header.");
    const std::size_t r = t.n_rows() - 1;
    StageRecord s;
    s.stage = t.text(r, "stage");
    s.time = t.number(r, "time");
    s.steps = whole_number(t, r, "steps");
    s.wall_seconds = t.number(r, "wall_seconds");
    const unsigned long at_rest = whole_number(t, r, "at_rest");
    if (at_rest > 1)
      throw InputError(t.where(r) + ": column 'at_rest': '" +
                       t.text(r, "at_rest") + "' is neither 0 nor 1.");
    s.at_rest = at_rest == 1;
    s.rms_speed = t.number(r, "rms_speed");
    s.particles = static_cast<unsigned int>(whole_number(t, r, "particles"));
    s.soil = static_cast<unsigned int>(whole_number(t, r, "soil"));
    s.height = t.number(r, "height");
    s.void_ratio = t.number(r, "void_ratio");
    s.void_ratio_core = t.number(r, "void_ratio_core");
    s.coordination = t.number(r, "coordination");
    s.strip_mean_stress = t.number(r, "strip_mean_stress");
    s.cap_force_soil = t.number(r, "cap_force_soil");
    s.cap_force_membrane = t.number(r, "cap_force_membrane");
    s.membrane_force_soil = t.number(r, "membrane_force_soil");
    s.membrane_force_membrane = t.number(r, "membrane_force_membrane");
    if (t.has_column("lateral_pressure"))
      s.lateral_pressure = t.number(r, "lateral_pressure");
    return s;
  }

  SpecimenEnd specimen_end(const std::string &specimen_directory)
  {
    // the first stage that did not come to rest, else the last
    SpecimenEnd e;
    for (const auto &name : SpecimenBuilder::stage_names())
      {
        const std::string file = specimen_directory + "/" + name + "/stage.csv";
        if (!std::filesystem::exists(file))
          continue;
        const StageRecord s = read_stage_record(file);
        e.stage = name;
        e.at_rest = s.at_rest;
        e.time = s.time;
        e.rms_speed = s.rms_speed;
        e.found = true;
        if (!s.at_rest)
          return e;
      }
    if (!e.found || e.stage != SpecimenBuilder::stage_names().back())
      {
        e = SpecimenEnd{};
        e.stage = SpecimenBuilder::stage_names().back();
      }
    return e;
  }
} // namespace torshear::dem
