#ifndef TORSHEAR_COUPLING_GAP_METRIC_H
#define TORSHEAR_COUPLING_GAP_METRIC_H

#include "coupling/analysis/curve_comparison.h"

#include <set>
#include <string>
#include <vector>

namespace torshear::gap
{
  /** @brief A model's G and D per amplitude (strain and D in percent). */
  struct ModelCurve
  {
    std::string source; ///< which model produced it
    std::vector<double> gamma_percent, modulus, damping_percent; ///< G [Pa]
    /// the run's own scatter of G [Pa] and D [%]: |cycle 1 - mean of the
    /// cycles| per amplitude, the sigma of a two-cycle mean (empty when
    /// the curve is not a run's)
    std::vector<double> modulus_scatter, damping_scatter;
  };

  /** @brief What a model is compared with: a lab test or a twin's truth. */
  struct TargetCurve
  {
    std::string label;
    std::vector<double> gamma_percent, modulus, damping_percent; ///< G [Pa]
    std::vector<bool> use; ///< points that count (empty: all)
  };

  /**
   * @brief The noise floor (science notes 6.5) of the three quantities: the
   * small-strain level ln G0 (SD between curves of ln G at their smallest
   * strain), the shape ln(G/G0) and D per strain band (pooled SDs in log
   * strain), between curves that should agree: lab replicates and loading
   * frequencies; DEM cycles of one run and packings of other seeds. Lab and
   * DEM add in quadrature, never below the stated minima.
   */
  struct GapNoise
  {
    double sd_log_g0 = 0.0, lab_log_g0 = 0.0, dem_log_g0 = 0.0; ///< [-]
    std::vector<double> sd_shape, lab_shape, dem_shape; ///< ln(G/G0) per band
    std::vector<double> sd_damping, lab_damping, dem_damping; ///< [pp]
  };

  /** @brief Pooled spreads of `lab` and `dem` curves (each may be one). */
  GapNoise gap_noise_floor(const std::vector<TargetCurve> &lab,
                           const std::vector<ModelCurve> &dem,
                           const coupling::StrainBands &bands,
                           double min_log = 0.01, double min_damping = 0.1);

  /** @brief One quantity in one band: sum of squared normalised residuals. */
  struct GapTerm
  {
    std::string quantity; ///< "Gmax" (ln G0), "G/G0" (ln, shape) or "D"
    std::string band;
    unsigned int n = 0;
    double chi2 = 0.0;
    double mean_residual = 0.0; ///< model - target (ln units or pp)
  };

  /** @brief The gap of a model against targets, term by term. */
  struct Gap
  {
    std::vector<GapTerm> terms; ///< Gmax, then G/G0 per band, D per band
    double chi2 = 0.0;
    unsigned int n = 0;
    /// every counted residual (model - target; ln units or pp), the SD it
    /// was divided by, and a key (target, quantity, point) that pairs it
    /// with the same residual of another model against the same targets
    std::vector<double> residuals, sigmas;
    std::vector<long long> keys;
    unsigned int n_targets = 0;
    double log_det = 0.0; ///< sum of ln(sigma^2) over the residuals
    /** @brief -2 ln L of Gaussian residuals up to a constant: chi2 + log_det. */
    double deviance() const { return chi2 + log_det; }
    /** @brief chi2 over the residuals whose key is in `keys`. */
    double chi2_on(const std::set<long long> &keys) const;
    /** @brief chi2 + log_det over the residuals whose key is in `keys`. */
    double deviance_on(const std::set<long long> &keys) const;
    /** @brief chi2 above the 95 % quantile of chi2 with n dof. */
    bool significant() const;
    /** @brief chi2 of the terms of one band (Gmax counts as "Gmax"). */
    double band_chi2(const std::string &band) const;
    /** @brief Adds another target's terms (same bands). */
    void add(const Gap &other);
  };

  /** @brief The residual keys every one of `gaps` has. */
  std::set<long long> common_keys(const std::vector<const Gap *> &gaps);

  /** @brief CDF of chi2 with `dof` degrees of freedom at x (Boost.Math;
   * 1 at x >= 0 for dof = 0). */
  double chi2_cdf(double dof, double x);

  /** @brief 95 % quantile of chi2 with n dof (Boost.Math; 0 for n = 0). */
  double chi2_quantile_95(unsigned int n);

  /**
   * @brief Model interpolated onto the target's strains (ln G and D linear
   * in log gamma, no extrapolation); G0 of both is G at the target's
   * smallest strain the model covers. Residuals normalised by the noise:
   * Gmax: (ln G0_m - ln G0_t) / sd_lnG0; shape: (ln(G/G0)_m - ln(G/G0)_t) /
   * sd_shape of the band; D: (D_m - D_t) / sd_D of the band
   * (docs/theory/gap_diagnosis.md). Points flagged off in target.use do not
   * count (the G0 point still normalises).
   */
  Gap gap_between(const ModelCurve &model, const TargetCurve &target,
                  const GapNoise &noise, const coupling::StrainBands &bands);

  /**
   * @brief gap_between's chi2 alone, without recording the residuals (the
   * fits' 401-value scans).
   */
  double chi2_between(const ModelCurve &model, const TargetCurve &target,
                      const GapNoise &noise,
                      const coupling::StrainBands &bands);

  /**
   * @brief The same at isolated points (held-out amplitudes of a twin):
   * absolute ln G against sqrt(sd_lnG0^2 + sd_shape^2) in the place of the
   * Gmax and shape terms (quantity "G"), D as before.
   */
  Gap pointwise_gap(const ModelCurve &model, const TargetCurve &target,
                    const GapNoise &noise, const coupling::StrainBands &bands);

  /** @brief Model value at a strain (NaN outside its range). */
  void interpolate_model(const ModelCurve &model, double gamma_percent,
                         double &modulus, double &damping_percent);
} // namespace torshear::gap

#endif
