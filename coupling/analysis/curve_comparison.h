#ifndef TORSHEAR_COUPLING_ANALYSIS_CURVE_COMPARISON_H
#define TORSHEAR_COUPLING_ANALYSIS_CURVE_COMPARISON_H

#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief A degradation curve; strain and damping in percent. */
  struct DegradationCurve
  {
    std::string label;
    std::vector<double> gamma_percent; ///< increasing
    std::vector<double> modulus_ratio; ///< G/G0 [-]
    std::vector<double> damping_percent;
  };

  /** @brief Strain bands [%]: edges e_1 < e_2 < ... split (0, inf). */
  struct StrainBands
  {
    std::vector<double> edges{1.0e-3, 1.0e-2};
    std::vector<std::string> names{"small", "medium", "large"};
    /** @brief Index of the band holding gamma [%]. */
    unsigned int band_of(double gamma_percent) const;
    unsigned int n_bands() const
    {
      return static_cast<unsigned int>(edges.size() + 1);
    }
  };

  /**
   * @brief Linear interpolation in log10(gamma) of G/G0 and D; NaN outside
   * the curve's strain range (no extrapolation).
   */
  void interpolate_log_strain(const DegradationCurve &curve,
                              double gamma_percent, double &modulus_ratio,
                              double &damping_percent);

  /** @brief Spread between curves per band (the noise floor). */
  struct BandSpread
  {
    std::string band;
    unsigned int n_points = 0;     ///< grid points used
    double sd_modulus_ratio = 0.0; ///< pooled SD of G/G0 [-]
    double sd_damping = 0.0;       ///< pooled SD of D [percentage points]
  };

  /**
   * @brief Pooled standard deviation between curves on a log grid (10 points
   * per decade) where at least two curves cover the strain
   * (science notes 6.5).
   */
  std::vector<BandSpread>
  spread_between(const std::vector<DegradationCurve> &curves,
                 const StrainBands &bands);

  /** @brief Residuals of a curve against a reference, per band. */
  struct BandResidual
  {
    std::string band;
    unsigned int n_points = 0;
    double rms_modulus_ratio = 0.0;  ///< [-]
    double rms_damping = 0.0;        ///< [percentage points]
    double normalised_modulus = 0.0; ///< rms / noise SD (NaN if no noise)
    double normalised_damping = 0.0;
    bool significant = false; ///< a normalised rms above 2
  };

  /**
   * @brief Interpolates `model` onto the strains of `reference` (log strain)
   * and returns the residuals (model - reference) per band, normalised by the
   * noise floor of that band.
   */
  std::vector<BandResidual>
  compare_curves(const DegradationCurve &reference,
                 const DegradationCurve &model, const StrainBands &bands,
                 const std::vector<BandSpread> &noise);
} // namespace torshear::coupling

#endif
