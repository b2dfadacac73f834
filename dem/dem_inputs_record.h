#ifndef TORSHEAR_DEM_DEM_INPUTS_RECORD_H
#define TORSHEAR_DEM_DEM_INPUTS_RECORD_H

#include "common/inputs_record.h"
#include "dem/dem_parameters.h"

namespace torshear::dem
{
  /**
   * @brief The 'dem' entries that shape a state: simulation (but not the
   * end time and the thread count, which do not change a step's numbers),
   * the materials in use, the contact law, the walls in use and the
   * particles (for a particle CSV its path and a hash of its bytes; for
   * the insertion every entry). Not recorded: the output subsection and the
   * motion groups (the drivers set them from their own recorded entries).
   * Paths as in the .prm ("dem/materials/material 0/friction").
   */
  InputsRecord dem_inputs_record(const DemParameters &p);

  /**
   * @brief FNV-1a 64-bit hash of a file's bytes, in hexadecimal;
   * InputError naming the file if it cannot be read.
   */
  std::string file_hash(const std::string &file_name);
} // namespace torshear::dem

#endif
