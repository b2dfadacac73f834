#ifndef TORSHEAR_COUPLING_TORSION_SETTLE_CHECK_H
#define TORSHEAR_COUPLING_TORSION_SETTLE_CHECK_H

#include "dem/specimen/torsion_test.h"

#include <string>
#include <vector>

namespace torshear::coupling
{
  /**
   * @brief The largest error, as a fraction of the first amplitude's top
   * twist, that the creep before the drive may put into one strip's
   * in-phase twist: with ten strips of a linear profile (their twists'
   * spread about theta^2 / 12 each), one strip off by 0.05 theta costs the
   * profile's R^2 about 0.003, all ten about 0.03
   * (docs/theory/torsion_test.md).
   */
  constexpr double creep_limit = 0.05;

  /** @brief How still the specimen was when the drive began. */
  struct SettleCheck
  {
    double from = 0.0, to = 0.0; ///< the window before the first drive [s]
    unsigned int periods = 0;    ///< its length in first-amplitude periods
    double drift = 0.0;    ///< largest change of a strip's twist over it [rad]
    double in_phase = 0.0; ///< largest in-phase amplitude of a strip [rad]
    double ratio = 0.0;    ///< in_phase / the first amplitude's top twist [-]
  };

  /**
   * @brief From strip_twist.csv in `directory`: over the last `cycles`
   * periods of the first amplitude before its drive (fewer if the settle
   * time is shorter, at least one), each strip's twist analysed as its
   * profile is (in_phase_amplitude: an offset and a linear drift removed,
   * the part in phase with the drive-to-be kept), the largest of them and
   * the largest plain change. So `ratio` is the error that the creep alone
   * would put into the first amplitude's profile; a drift linear in time,
   * which that fit removes, does not count. NaN if the settle time is
   * shorter than one period or the record has too few rows in it.
   */
  SettleCheck settle_check(const std::string &directory,
                           const std::vector<dem::TwistSegment> &segments,
                           double start_time, unsigned int cycles);

  /**
   * @brief Sentences for the report: the rest stage's outcome (rest_csv,
   * if not empty) and the settle check, with a warning when `ratio` is
   * above creep_limit.
   */
  std::string settle_summary(const SettleCheck &c, const std::string &rest_csv);
} // namespace torshear::coupling

#endif
