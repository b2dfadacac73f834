#ifndef TORSHEAR_COUPLING_TORSION_RUN_H
#define TORSHEAR_COUPLING_TORSION_RUN_H

#include "dem/dem_parameters.h"
#include "dem/specimen_parameters.h"
#include "dem/torsion_test_parameters.h"

#include <ostream>
#include <string>

namespace torshear::coupling
{
  /** @brief How `torshear run` proceeds. */
  enum class TorsionRunMode
  {
    fresh,   ///< the twist from the confined specimen
    resume,  ///< from the twist's running checkpoint (if any)
    analyse  ///< analysis and report of a finished twist only
  };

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
