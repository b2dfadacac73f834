#ifndef TORSHEAR_COUPLING_GAP_REPORT_SECTIONS_H
#define TORSHEAR_COUPLING_GAP_REPORT_SECTIONS_H

#include "coupling/gap/run.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

/**
 * @file The sections of the gap report (coupling/gap/report.h), one writer
 * each, in the report's order, with the number formatting they share: not
 * an interface of the library. Each section writes its Markdown into `md`
 * and its table into <out>/<table>.csv.
 */
namespace torshear::gap::internal
{
  /** @brief A number in a report, p significant digits. */
  std::string format_value(double v, int p = 3);
  /** @brief "1 DEM run", "3 DEM runs". */
  std::string runs(unsigned int n);
  /** @brief "none" or "effect = value, ...". */
  std::string settings_text(const EffectSettings &s);
  /** @brief sqrt(chi2 / n): 1 at the noise floor. */
  double normalised_rms(const Gap &g);
  std::string yes(bool b);
  /** "(how to read it: docs/theory/gap_diagnosis.md#ANCHOR)": the fixed
   *  explanation of a report section, kept in the theory page. */
  std::string how_to_read(const std::string &anchor);
  /** @brief The where-table of one gap: rows per quantity and band. */
  void where_rows(std::ostringstream &md, std::ofstream &csv,
                  const std::string &target, const Gap &g);
  /** @brief One curve's rows of curves.csv. */
  void write_curve(std::ofstream &o, const std::string &label,
                   const std::string &kind, const std::vector<double> &g,
                   const std::vector<double> &m, const std::vector<double> &d);

  // the sections, in the report's order
  void write_opening(const GapResults &results, const std::string &out,
                     std::ostringstream &md);
  void write_baselines(const GapResults &results, const std::string &out,
                       std::ostringstream &md);
  void write_noise_floor(const GapResults &results, const std::string &out,
                         std::ostringstream &md);
  void write_where(const GapResults &results, const std::string &out,
                   std::ostringstream &md);
  void write_which(const GapResults &results, const std::string &out,
                   std::ostringstream &md);
  void write_how_far(const GapResults &results, const std::string &out,
                     std::ostringstream &md);
  void write_responses(const GapResults &results, const std::string &out,
                       std::ostringstream &md);
  void write_quality(const GapResults &results, const std::string &out,
                     std::ostringstream &md);
  void write_twins(const GapResults &results, const std::string &out,
                   std::ostringstream &md);
  void write_identifiability(const GapResults &results, const std::string &out,
                             std::ostringstream &md);
  void write_figure_curves(const GapResults &results, const std::string &out,
                           std::ostringstream &md);
} // namespace torshear::gap::internal

#endif
