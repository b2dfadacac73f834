#ifndef TORSHEAR_COUPLING_ANALYSIS_DEGRADATION_MODELS_H
#define TORSHEAR_COUPLING_ANALYSIS_DEGRADATION_MODELS_H

namespace torshear::coupling
{
  /**
   * @brief Modified hyperbolic curve (Darendeli 2001; Menq 2003), strains
   * in percent as in those models (docs/theory/degradation_models.md):
   * G/G0 = 1 / (1 + (gamma / gamma_r)^a), eq. (1);
   * D = b (G/G0)^0.1 D_M(gamma; gamma_r, a) + D_min, eqs. (2)-(4).
   */
  struct ModifiedHyperbolic
  {
    double reference_strain; ///< gamma_r [%]
    double curvature;        ///< a [-]
    double damping_min;      ///< D_min [%]
    double scaling;          ///< b [-]

    double modulus_ratio(double gamma_percent) const;
    double damping_percent(double gamma_percent) const;
  };

  /** @brief Masing damping of the hyperbolic backbone (a = 1), eq. (2) [%]. */
  double masing_damping_hyperbolic(double gamma_percent,
                                   double reference_strain_percent);

  /** @brief Masing damping with Darendeli's curvature correction, eq. (3) [%]. */
  double masing_damping(double gamma_percent, double reference_strain_percent,
                        double curvature);

  /**
   * @brief Darendeli (2001) parameters from plasticity index PI [%], OCR
   * [-], mean effective stress over 1 atm [-], frequency [Hz] and number of
   * cycles N [-], eqs. (5)-(8).
   */
  ModifiedHyperbolic darendeli_parameters(double plasticity_index, double ocr,
                                          double stress_ratio, double frequency,
                                          double n_cycles);

  /**
   * @brief Menq (2003) parameters from the uniformity coefficient Cu [-],
   * D50 [mm], mean effective stress over 1 atm [-] and N [-], eqs. (9)-(12).
   */
  ModifiedHyperbolic menq_parameters(double uniformity, double d50_mm,
                                     double stress_ratio, double n_cycles);

  /**
   * @brief Hardin-Drnevich (1972) hyperbolic curve with a damping floor:
   * G/G0 = 1/(1 + gamma/gamma_r), D = D_min + D_max (1 - G/G0), eq. (13).
   */
  struct HardinDrnevich
  {
    double reference_strain; ///< gamma_r [%]
    double damping_max;      ///< D_max [%]
    double damping_min;      ///< D_min [%]
    double modulus_ratio(double gamma_percent) const;
    double damping_percent(double gamma_percent) const;
  };

  /** @brief Masing damping of a hyperbolic backbone, x = gamma_a/gamma_r,
   * as a fraction (science notes 3.5): (4/pi)(1+1/x)(1-ln(1+x)/x) - 2/pi. */
  double masing_damping_closed_form(double x);

  /** Atmospheric pressure used to normalise stresses [Pa]. */
  constexpr double atmospheric_pressure = 101.3e3;
} // namespace torshear::coupling

#endif
