#ifndef TORSHEAR_COUPLING_TORSION_TORSION_RUN_H
#define TORSHEAR_COUPLING_TORSION_TORSION_RUN_H

#include "dem/dem_parameters.h"
#include "dem/specimen/parameters.h"
#include "dem/specimen/torsion_test.h"
#include "dem/specimen/torsion_test_parameters.h"

#include <ostream>
#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief How `torshear run` proceeds. */
  enum class TorsionRunMode
  {
    fresh,  ///< the twist from the confined specimen
    resume, ///< from the twist's running checkpoint (if any)
    analyse ///< analysis and report of a finished twist only
  };

  /** @brief Where a cyclic twist lives and its schedule. */
  struct CyclicTwist
  {
    std::string specimen_directory; ///< the confined specimen's stages
    std::string twist_directory;    ///< series.csv and the twist's outputs
    std::vector<dem::TwistSegment> segments; ///< on the specimen's clock
    double height = 0.0, radius = 0.0;       ///< H (base to cap face), R [m]
    double bulk_density = 0.0; ///< soil mass / (pi R^2 H) [kg/m^3]
    unsigned int n_soil = 0, n_particles = 0;
    double start_time = 0.0; ///< the test's start (after any rest) [s]
    std::string rest_csv;    ///< the rest stage's record, or empty
  };

  /**
   * @brief The specimen (built once, or taken from 'specimen from') and the
   * cyclic twist continuing its confined state, recorded in
   * <output>/twist/series.csv; no analysis. `analyse` steps nothing and
   * throws InputError if the twist has not finished.
   */
  CyclicTwist run_cyclic_twist(const dem::DemParameters &base,
                               const dem::SpecimenParameters &sp,
                               const dem::TorsionTestParameters &tp,
                               const std::string &parameters_text,
                               TorsionRunMode mode, std::ostream &log);

  /**
   * @brief The cyclic torsional shear test end to end
   * (docs/theory/torsion_test.md): the specimen (built once into the
   * output directory, or taken from 'specimen from'), the twist continuing
   * the confined specimen's state, G and D per amplitude, the continuum
   * reference alongside, profiles, the lab comparison and the report with
   * figures in <output>/twist/. InputError before anything is written for
   * bad input.
   * @param parameters_text the .prm as parsed (parameters_used.prm)
   * @param script_directory where plot_run.py lives
   * @return the report's file name
   */
  std::string run_torsion_test(const dem::DemParameters &base,
                               const dem::SpecimenParameters &sp,
                               const dem::TorsionTestParameters &tp,
                               const std::string &parameters_text,
                               TorsionRunMode mode,
                               const std::string &script_directory,
                               std::ostream &log);
} // namespace torshear::coupling

#endif
