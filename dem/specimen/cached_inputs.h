#ifndef TORSHEAR_DEM_SPECIMEN_CACHED_INPUTS_H
#define TORSHEAR_DEM_SPECIMEN_CACHED_INPUTS_H

#include "common/inputs_record.h"
#include "dem/dem_parameters.h"
#include "dem/specimen/parameters.h"
#include "dem/specimen/torsion_test_parameters.h"

#include <string>

namespace torshear::dem
{
  /**
   * @brief The inputs that shape the end state of preparation phase
   * `phase` (1-3): the code version, the 'dem' entries
   * (dem_inputs_record), the rest test, and the 'specimen' entries of the
   * phases up to `phase` (the confining pressure and the test friction
   * from phase 2 on). So `--from-phase 3` may reuse phase 2 after a change
   * of the membrane, not after a change of the cap.
   */
  InputsRecord specimen_inputs_record(const DemParameters &dem,
                                      const SpecimenParameters &specimen,
                                      unsigned int phase = 3);

  /**
   * @brief The inputs that shape the twist's states (its checkpoints, the
   * rest before it, twist.h5): the confined specimen's and the
   * 'torsional test' entries that change the motion (schedule, loading,
   * rest, recording); not those of the analysis alone (loop harmonics,
   * strips, continuum, lab). A twist of another case's specimen ('specimen
   * from', reused as it is) records that directory and a hash of the
   * reused state's own record (`reused_specimen_record`) in place of the
   * 'specimen' entries: a rebuilt source specimen invalidates the twist.
   */
  InputsRecord twist_inputs_record(const DemParameters &dem,
                                   const SpecimenParameters &specimen,
                                   const TorsionTestParameters &test,
                                   const std::string &reused_specimen_record);

  /**
   * @brief Before a cached state `file` is reused: InputError (exit 2)
   * when the inputs it was made from differ from `requested`, naming each
   * entry that differs (cached -> requested) and `remedy` (how to rebuild
   * or to reuse it on purpose); also when it has no record (made by an
   * earlier version). Nothing is written or removed.
   */
  void require_same_inputs(const std::string &file,
                           const InputsRecord &requested,
                           const std::string &remedy);
} // namespace torshear::dem

#endif
