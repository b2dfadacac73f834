#ifndef TORSHEAR_COUPLING_GAP_METRIC_H
#define TORSHEAR_COUPLING_GAP_METRIC_H

#include "coupling/curve_comparison.h"

#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief A model's G and D per amplitude (strain and D in percent). */
  struct ModelCurve
  {
    std::string source; ///< which model produced it
    std::vector<double> gamma_percent, modulus, damping_percent; ///< G [Pa]
  };

  /** @brief What a model is compared with: a lab test or a twin's truth. */
  struct TargetCurve
  {
    std::string label;
    std::vector<double> gamma_percent, modulus, damping_percent; ///< G [Pa]
    std::vector<bool> use; ///< points that count (empty: all)
  };

  /**
   * @brief The noise floor per strain band (science notes 6.5): pooled SD
   * of ln G and of D [percentage points] between curves that should agree
   * (lab replicates and loading frequencies; DEM packings of other seeds),
   * the two added in quadrature, never below the stated minima.
   */
  struct GapNoise
  {
    std::vector<double> sd_log_modulus; ///< per band [-]
    std::vector<double> sd_damping;     ///< per band [percentage points]
    std::vector<double> lab_log_modulus, lab_damping; ///< the lab's share
    std::vector<double> dem_log_modulus, dem_damping; ///< the DEM's share
  };

  /** @brief Pooled spreads of `lab` and `dem` curves (each may be one). */
  GapNoise gap_noise_floor(const std::vector<TargetCurve> &lab,
                         const std::vector<ModelCurve> &dem,
                         const StrainBands &bands,
                         double min_log_modulus = 0.02,
                         double min_damping = 0.1);

  /** @brief One quantity in one band: sum of squared normalised residuals. */
  struct GapTerm
  {
    std::string quantity; ///< "G" (ln G) or "D"
    std::string band;
    unsigned int n = 0;
    double chi2 = 0.0;
    double mean_residual = 0.0; ///< model - target, unnormalised (ln G or pp)
  };

  /** @brief The gap of a model against targets, term by term. */
  struct Gap
  {
    std::vector<GapTerm> terms; ///< G per band, then D per band
    double chi2 = 0.0;
    unsigned int n = 0;
    /** @brief chi2 above the 95 % quantile of chi2 with n dof. */
    bool significant() const;
    /** @brief chi2 of the terms of one band (both quantities). */
    double band_chi2(const std::string &band) const;
    /** @brief Adds another target's terms (same bands). */
    void add(const Gap &other);
  };

  /** @brief 95 % quantile of chi2 with n dof (series of the incomplete gamma). */
  double chi2_quantile_95(unsigned int n);

  /**
   * @brief Model interpolated onto the target's strains (ln G and D linear
   * in log gamma, no extrapolation), residuals normalised by the noise of
   * each point's band: r_G = (ln G_m - ln G_t) / sd_lnG, r_D = (D_m - D_t) /
   * sd_D (docs/theory/gap_diagnosis.md).
   */
  Gap gap_between(const ModelCurve &model, const TargetCurve &target,
                  const GapNoise &noise, const StrainBands &bands);

  /** @brief Model value at a strain (NaN outside its range). */
  void interpolate_model(const ModelCurve &model, double gamma_percent,
                         double &modulus, double &damping_percent);
} // namespace torshear::coupling

#endif
