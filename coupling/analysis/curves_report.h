#ifndef TORSHEAR_COUPLING_ANALYSIS_CURVES_REPORT_H
#define TORSHEAR_COUPLING_ANALYSIS_CURVES_REPORT_H

#include "coupling/analysis/curve_comparison.h"
#include "coupling/analysis/curves_parameters.h"
#include "coupling/analysis/lab_data.h"

#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief A lab curve (one test at one frequency) as a DegradationCurve. */
  DegradationCurve to_curve(const std::vector<LabRecord> &records);

  /** @brief Noise floor per band: frequency, replicate and combined spread. */
  struct NoiseFloor
  {
    std::vector<BandSpread> frequency, replicate, combined;
  };

  /**
   * @brief Spread between the frequencies of each test and between
   * replicates at a common frequency, pooled; combined = sqrt(sum of
   * squares) (science notes 6.5).
   */
  NoiseFloor noise_floor(const std::vector<LabRecord> &records,
                         const std::vector<std::string> &tests,
                         const StrainBands &bands);

  /**
   * @brief `torshear curves`: lab points, model fits, residuals, noise floor
   * as CSV and Markdown in the output directory, then the plots. All
   * inputs are read and checked before anything is written.
   * @return the files written
   */
  std::vector<std::string> write_curves_report(const CurvesParameters &p,
                                               const std::string &plot_script);
} // namespace torshear::coupling

#endif
