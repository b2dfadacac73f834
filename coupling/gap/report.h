#ifndef TORSHEAR_COUPLING_GAP_REPORT_H
#define TORSHEAR_COUPLING_GAP_REPORT_H

#include "coupling/gap/run.h"

#include <string>

namespace torshear::gap
{
  /**
   * @brief report.md and the CSV tables of a gap diagnosis in the output
   * directory (noise_floor, where, ranking, greedy, heldout, responses,
   * twins, confusion, curves), then the figures with plot_gap.py.
   * @return the report's file name
   */
  std::string write_gap_report(const GapResults &results,
                               const std::string &script_directory);
} // namespace torshear::gap

#endif
