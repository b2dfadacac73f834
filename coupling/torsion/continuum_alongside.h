#ifndef TORSHEAR_COUPLING_TORSION_CONTINUUM_ALONGSIDE_H
#define TORSHEAR_COUPLING_TORSION_CONTINUUM_ALONGSIDE_H

#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief The DEM specimen and test the continuum reference mirrors. */
  struct ContinuumAlongsideInput
  {
    double radius = 0.025, height = 0.1; ///< R, H (cap face) [m]
    double band_fraction = 0.1;          ///< glued top band b [-]
    double base_fraction = 0.1;          ///< fixed base band b0 [-]
    double confining_pressure = 100e3;   ///< [Pa]
    double unit_weight = 0.0;            ///< bulk density x g [N/m^3]
    double pressure_exponent = 0.5;      ///< n of G0 = G_ref (p/p_ref)^n [-]
    double shear_modulus = 0.0;     ///< G_ref: the DEM's small-strain G [Pa]
    double reference_strain = 5e-4; ///< gamma_r of the backbone [-]
    double representative_radius = 0.8; ///< r / R [-]
    std::vector<double> theta;          ///< top twists of the profiles [rad]
    unsigned int refinements = 3;
  };

  /** @brief One profile of the continuum at a top twist. */
  struct ContinuumProfile
  {
    double theta = 0.0;                  ///< [rad]
    double modulus = 0.0;                ///< lab way, T H / (J theta) [Pa]
    double material_modulus = 0.0;       ///< G_ref (mid-height) [Pa]
    std::vector<double> z, twist, gamma; ///< DEM heights [m], [rad], [-]
  };

  /**
   * @brief Hyperbolic reference strain fitted to a DEM degradation curve:
   * least squares of G/G0 - 1/(1 + gamma/gamma_r) in gamma_r over a log
   * grid refined by golden section; gamma [-] and ratio [-] of the
   * amplitudes with a finite G. Returns `fallback` if fewer than two.
   */
  double fit_reference_strain(const std::vector<double> &gamma,
                              const std::vector<double> &ratio,
                              double fallback);

  /**
   * @brief The continuum reference of the DEM specimen
   * (docs/theory/torsion_test.md, "Continuum reference"): the axisymmetric
   * torsion model of fem/ on the deformable height H (1 - b0) (the fixed
   * base band is the fixed base, the glued band the rigid top band b H),
   * Hardin-Drnevich backbone with G_ref, n and gamma_r, loaded
   * monotonically to each theta; profiles on the DEM's heights. G_ref is
   * set so that the continuum's lab-way modulus (gamma = theta r / H over
   * the whole height) at small strain equals in.shear_modulus, the DEM's.
   */
  std::vector<ContinuumProfile>
  run_continuum_alongside(const ContinuumAlongsideInput &in,
                          unsigned int n_heights = 40);
} // namespace torshear::coupling

#endif
