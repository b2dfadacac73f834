#ifndef TORSHEAR_DEM_SPECIMEN_STAGE_RECORD_H
#define TORSHEAR_DEM_SPECIMEN_STAGE_RECORD_H

#include <limits>
#include <string>

namespace torshear::dem
{
  /**
   * @brief How one preparation stage ended: the row of its stage.csv,
   * written by the preparation (dem/specimen/driver.h) and read back by
   * column name by the specimen report and the gap diagnosis.
   */
  struct StageRecord
  {
    static constexpr double unknown = std::numeric_limits<double>::quiet_NaN();
    std::string stage;             ///< the stage's name ("phase3")
    double time = unknown;         ///< simulated time [s]
    unsigned long steps = 0;       ///< [-]
    double wall_seconds = unknown; ///< wall-clock of the stepping [s]
    bool at_rest = false;
    double rms_speed = unknown;               ///< [m/s]
    unsigned int particles = 0;               ///< every particle [-]
    unsigned int soil = 0;                    ///< soil particles [-]
    double height = unknown;                  ///< H, the cap's lower face [m]
    double void_ratio = unknown;              ///< pi R^2 H / V_s - 1 [-]
    double void_ratio_core = unknown;         ///< centres in 0.2-0.8 H [-]
    double coordination = unknown;            ///< soil coordination [-]
    double strip_mean_stress = unknown;       ///< [Pa]
    double cap_force_soil = unknown;          ///< upward on cap and band [N]
    double cap_force_membrane = unknown;      ///< [N]
    double membrane_force_soil = unknown;     ///< outward on the membrane [N]
    double membrane_force_membrane = unknown; ///< [N]
    double lateral_pressure = unknown;        ///< soil on the membrane [Pa]
  };

  /** @brief stage.csv of one record: its comment, header and row. */
  std::string stage_record_csv(const StageRecord &record);

  /**
   * @brief The last row of a stage.csv, by column name (CsvTable); a file
   * of an earlier version without lateral_pressure leaves it unknown.
   * InputError naming the file, line and column for anything unreadable.
   */
  StageRecord read_stage_record(const std::string &file);

  /** @brief How a specimen's preparation ended: its first stage that did
   * not come to rest, else its last stage. */
  struct SpecimenEnd
  {
    std::string stage;  ///< that stage's name (e.g. "phase3")
    bool found = false; ///< its stage.csv was read
    bool at_rest = false;
    double time = std::numeric_limits<double>::quiet_NaN(); ///< simulated [s]
    double rms_speed = std::numeric_limits<double>::quiet_NaN(); ///< [m/s]
  };

  /**
   * @brief From the stage.csv of each stage in <specimen_directory>: the
   * first stage that ended without coming to rest (at_rest false), else the
   * last stage (at_rest true). found = false when the last stage has no
   * stage.csv and no earlier one failed (a specimen read from elsewhere).
   */
  SpecimenEnd specimen_end(const std::string &specimen_directory);
} // namespace torshear::dem

#endif
