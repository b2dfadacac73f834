#ifndef TORSHEAR_TESTS_FUZZ_FUZZ_SEEDS_H
#define TORSHEAR_TESTS_FUZZ_FUZZ_SEEDS_H

#include "dem/dem_parameters.h"
#include "dem/material_table.h"
#include "dem/particle_arrays.h"

#include <string>
#include <vector>

namespace torshear::fuzz
{
  /** @brief A valid input the mutations start from. */
  struct Seed
  {
    std::string file_name; ///< the name the mutated copy is written under
    std::string text;
    /// not empty: the relative input paths of a (mutated) copy are made
    /// absolute from here after the mutation, so that the inputs do not
    /// depend on where the source tree is
    std::string directory;
  };

  /** @brief In `set key = value` lines, every token of the value that is an
   * existing relative path from `directory` gets the absolute path. */
  std::string absolute_paths(const std::string &text,
                             const std::string &directory);

  /**
   * @brief Shipped cases of every module (dem, specimen and test, continuum,
   * curves, gap diagnosis), with their directory for absolute_paths.
   */
  std::vector<Seed> prm_seeds(const std::string &source_directory);

  /** @brief Shipped particle files whose beads are all of glass. */
  std::vector<Seed> particle_seeds(const std::string &source_directory);
  /** @brief The material table the particle files are read against. */
  dem::MaterialTable seed_materials();

  /** @brief The lab data file of the study. */
  std::vector<Seed> lab_seeds(const std::string &source_directory);

  /** @brief Three loops of a lagging sinusoid (time, gamma, tau). */
  Seed loop_seed();

  /** @brief A checkpoint of 27 beads and the run that can load it. */
  struct CheckpointSeed
  {
    dem::DemParameters parameters;
    dem::ParticleArrays particles;
    std::string bytes;
  };
  CheckpointSeed checkpoint_seed(const std::string &work_directory);
} // namespace torshear::fuzz

#endif
