#ifndef TORSHEAR_TESTS_FUZZ_HDF5_MUTATOR_H
#define TORSHEAR_TESTS_FUZZ_HDF5_MUTATOR_H

#include <random>
#include <string>

namespace torshear::fuzz
{
  /**
   * @brief Damages the structure of a valid HDF5 file in place (HDF5's C
   * API): one of its datasets, drawn at random, is removed, rewritten with
   * half its rows, rewritten as integers, rewritten as strings, or rewritten
   * with more rows and columns. Returns what was done, for the failure
   * report.
   */
  std::string damage_structure(const std::string &file, std::mt19937_64 &rng);
} // namespace torshear::fuzz

#endif
