#ifndef TORSHEAR_COUPLING_GAP_EMULATION_ERROR_H
#define TORSHEAR_COUPLING_GAP_EMULATION_ERROR_H

#include "coupling/gap/attribution.h"

#include <string>
#include <vector>

namespace torshear::gap
{
  /** @brief What the response library misses on a run it was not given. */
  struct EmulationError
  {
    /// RMS residuals in the units of the noise floor: ln G0, ln(G/G0) per
    /// band, D per band [pp]; a band no left-out point reached holds 0
    double log_g0 = 0.0;
    std::vector<double> shape, damping;
    std::vector<std::string> left_out; ///< "effect=value" of every sample
  };

  /**
   * @brief Leave-one-out check of the emulation (docs/theory/gap_diagnosis.md
   * section 8): every computed value of a DEM-level effect with computed
   * values on both sides is dropped from its response and emulated from the
   * rest, and the emulation is compared with the dropped run, as a model
   * with a target (gap_between, unit noise). The interval it is
   * interpolated over is twice the library's, so the RMS is an upper
   * estimate of the library's own interpolation error, and it holds the
   * DEM's run-to-run scatter: what parts a twin's DEM-level truth (a
   * separate run) from its emulation. Measurement-level responses are
   * exact and do not count.
   */
  EmulationError emulation_error(const ResponseLibrary &library,
                                 const coupling::StrainBands &bands);

  /**
   * @brief The twins' noise floor: the lab's spreads of `floor` (its lab_*
   * parts) and the emulation error in quadrature, never below the minima;
   * the emulation error is kept in the dem_* parts.
   */
  GapNoise twin_noise_floor(const GapNoise &floor, const EmulationError &e,
                            double min_log = 0.01, double min_damping = 0.1);

  /**
   * @brief `floor` with the emulation error added in quadrature to its
   * model part (dem_* and sd_*): what parts an emulated DEM-level
   * prediction on the real data's model from the lab, where a
   * measurement-level one, the model's own run through the measurement
   * chain, misses by `floor` alone.
   */
  GapNoise emulated_noise_floor(const GapNoise &floor, const EmulationError &e);

  /**
   * @brief The lab's part of `floor` alone (its lab_* parts, never below
   * the minima; no model part): the noise drawn on a twin's truth with
   * 'twin drawn noise = lab spread'. A twin's truth is a separate DEM run,
   * so it differs from its emulation by the library's own error already;
   * the fits divide by the whole twins' floor.
   */
  GapNoise lab_spread(const GapNoise &floor, double min_log = 0.01,
                      double min_damping = 0.1);
} // namespace torshear::gap

#endif
