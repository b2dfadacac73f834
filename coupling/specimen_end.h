#ifndef TORSHEAR_COUPLING_SPECIMEN_END_H
#define TORSHEAR_COUPLING_SPECIMEN_END_H

#include <limits>
#include <string>

namespace torshear::coupling
{
  /** @brief How a specimen's last preparation stage ended. */
  struct SpecimenEnd
  {
    std::string stage;   ///< the last stage's name (e.g. "phase3")
    bool found = false;  ///< its stage.csv was read
    bool at_rest = false;
    double time = std::numeric_limits<double>::quiet_NaN();      ///< simulated [s]
    double rms_speed = std::numeric_limits<double>::quiet_NaN(); ///< [m/s]
  };

  /**
   * @brief From <specimen_directory>/<last stage>/stage.csv (written by the
   * preparation, dem/specimen_driver.h): whether the built specimen was at
   * rest when its last stage ended. found = false when there is no such
   * file (a specimen read from elsewhere).
   */
  SpecimenEnd specimen_end(const std::string &specimen_directory);
} // namespace torshear::coupling

#endif
