#ifndef TORSHEAR_COUPLING_ANALYSIS_LAB_DATA_H
#define TORSHEAR_COUPLING_ANALYSIS_LAB_DATA_H

#include <limits>
#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief One measured point of a laboratory test (units as printed). */
  struct LabRecord
  {
    std::string test_id;            ///< e.g. TS1-100-01
    std::string test_type;          ///< RC | TS
    std::string psd;                ///< G1 | G2
    std::string water;              ///< saturated | dry
    double confinement_kpa;         ///< [kPa]
    double frequency_hz;            ///< [Hz]; NaN for RC
    unsigned int point;             ///< row order in the source table
    double gamma_percent;           ///< single amplitude [%]
    double damping_percent;         ///< [%]
    double modulus_mpa;             ///< secant G [MPa]
    double modulus_ratio;           ///< G/G0 as printed [-]
    std::vector<std::string> flags; ///< known inconsistencies of the source
  };

  /** @brief Selection criteria; empty strings and NaN match everything. */
  struct LabSelection
  {
    std::string test_id, test_type, psd, water;
    double confinement_kpa = std::numeric_limits<double>::quiet_NaN();
    double frequency_hz = std::numeric_limits<double>::quiet_NaN();
  };

  /**
   * @brief Loads lab_tests.csv into typed records and flags the source's
   * known inconsistencies (G/G0 that disagrees with G over the table's G0;
   * a table without G/G0 = 1; strain not monotonic). Throws InputError
   * naming file and line for malformed rows.
   */
  std::vector<LabRecord> load_lab_tests(const std::string &file_name);

  /** @brief Records matching the selection, in source order. */
  std::vector<LabRecord> select(const std::vector<LabRecord> &records,
                                const LabSelection &selection);

  /** @brief Distinct (test, frequency) curves, each sorted by strain. */
  std::vector<std::vector<LabRecord>>
  split_curves(const std::vector<LabRecord> &records);
} // namespace torshear::coupling

#endif
