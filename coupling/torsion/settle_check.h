#ifndef TORSHEAR_COUPLING_TORSION_SETTLE_CHECK_H
#define TORSHEAR_COUPLING_TORSION_SETTLE_CHECK_H

#include "dem/specimen/torsion_test.h"

#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief How still the specimen was when the drive began. */
  struct SettleCheck
  {
    double from = 0.0, to = 0.0; ///< the window before the first drive [s]
    double drift = 0.0; ///< largest change of a strip's twist over it [rad]
    double ratio = 0.0; ///< drift / the first amplitude's top twist [-]
  };

  /**
   * @brief From strip_twist.csv in `directory`: the largest change of a
   * strip's twist over the last period (at most) of the settle time before
   * the first amplitude's drive, against that amplitude's top twist.
   * NaN drift if the record has no row in that window (settle time 0).
   */
  SettleCheck settle_check(const std::string &directory,
                           const std::vector<dem::TwistSegment> &segments,
                           double start_time);

  /**
   * @brief Sentences for the report: the rest stage's outcome (rest_csv,
   * if not empty) and the settle check, with a warning when a strip
   * drifted by more than 0.1 of the first amplitude's top twist.
   */
  std::string settle_summary(const SettleCheck &c, const std::string &rest_csv);
} // namespace torshear::coupling

#endif
