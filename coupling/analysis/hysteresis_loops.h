#ifndef TORSHEAR_COUPLING_ANALYSIS_HYSTERESIS_LOOPS_H
#define TORSHEAR_COUPLING_ANALYSIS_HYSTERESIS_LOOPS_H

#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief A shear strain / shear stress record (SI: s, -, Pa). */
  struct LoopSeries
  {
    std::vector<double> time;      ///< [s]
    std::vector<double> gamma;     ///< shear strain [-]
    std::vector<double> tau;       ///< shear stress [Pa]
    std::string source = "series"; ///< file name, for messages
  };

  /** @brief Offset and drift removal before a record is split into cycles. */
  enum class Detrend
  {
    none,   ///< the record as it is
    mean,   ///< the mean of the lead-in off both signals (the apparatus's way)
    linear, ///< a least-squares line in time off both signals
  };

  /** @brief Options of the loop analysis (docs/theory/hysteresis_analysis.md). */
  struct LoopOptions
  {
    /// Offset and drift removal before splitting
    Detrend detrend = Detrend::mean;
    double lead_in = 0.0; ///< lead-in duration for 'mean' [s]; 0: whole record
    /// Crossing band: an up-crossing needs gamma to pass from below -h to
    /// above +h, h = fraction x robust amplitude [-] (noise immunity)
    double crossing_band = 0.2;
    /// analyse_loops_at only: > 0 evaluates each cycle on its periodic fit
    /// with this many harmonics (coupling/analysis/loop_smoothing.h) instead of the
    /// raw samples; 0 uses the samples [-]
    unsigned int harmonics = 0;
  };

  /** @brief Result of one complete cycle, eqs. (1)-(4). */
  struct CycleResult
  {
    unsigned int cycle;     ///< 1-based
    double t_start, t_end;  ///< [s]
    double gamma_amplitude; ///< gamma_pp / 2 [-]
    double tau_amplitude;   ///< tau_pp / 2 [Pa]
    double secant_modulus;  ///< G = tau_pp / gamma_pp [Pa]
    double loop_area;       ///< A_loop [Pa]
    double triangle_area;   ///< A_t [Pa]
    double damping_ratio;   ///< D = A_loop / (4 pi A_t) [-]
    unsigned int n_samples;
  };

  /**
   * @brief Splits the record into complete cycles between up-crossings of
   * the (detrended) strain and evaluates each loop. Throws InputError for
   * non-finite values, fewer than three samples, a strain with no reversal
   * or fewer than one complete cycle, naming the source and the sample.
   */
  std::vector<CycleResult> analyse_loops(const LoopSeries &series,
                                         const LoopOptions &options = {});

  /**
   * @brief The same with the cycles given by their start times (a record
   * whose drive is known, e.g. a prescribed twist): cycle c runs from the
   * first sample at or after start c to the first at or after start c+1
   * (included, so that the loop closes).
   */
  std::vector<CycleResult>
  analyse_loops_at(const LoopSeries &series,
                   const std::vector<double> &cycle_starts,
                   const LoopOptions &options = {});

  /** @brief Mean of cycles [first, last] (1-based, clamped) of G and D. */
  CycleResult average_cycles(const std::vector<CycleResult> &cycles,
                             unsigned int first, unsigned int last);

  /**
   * @brief Reads a CSV with a header line naming time,gamma,tau (s, -, Pa);
   * InputError naming file and line for malformed rows or non-finite values.
   */
  LoopSeries read_loop_csv(const std::string &file_name);
} // namespace torshear::coupling

#endif
