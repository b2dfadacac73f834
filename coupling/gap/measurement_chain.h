#ifndef TORSHEAR_COUPLING_GAP_MEASUREMENT_CHAIN_H
#define TORSHEAR_COUPLING_GAP_MEASUREMENT_CHAIN_H

#include "coupling/torsion/torsion_results.h"

namespace torshear::gap
{
  /**
   * @brief The apparatus and the measurement definition between the soil
   * and the numbers a laboratory reports (docs/theory/gap_diagnosis.md,
   * "measurement chain"). Each member with its neutral value is inactive.
   *
   * - membrane: a thin elastic latex tube of shear stiffness G_m t_m [N/m]
   *   glued to cap and base, twisted with the soil: T_m = G_m t_m 2 pi R^3
   *   theta / H in parallel, so tau gains 4 G_m t_m gamma / R;
   * - apparatus compliance: a torsional spring k_b in series with the drive,
   *   the twist read at the drive: theta_read = theta + T / k_b; set by the
   *   ratio c = J_p G_ref / (H k_b) at a fixed reference modulus G_ref,
   *   gamma_read = gamma + c tau / G_ref (elastic: G_app = G / (1 + c G / G_ref));
   * - strain radius: gamma and tau evaluated at r_eq instead of the
   *   recorded radius r (both scale by r_eq / r: G is unchanged, the strain
   *   axis moves).
   */
  struct MeasurementChain
  {
    double membrane_shear_stiffness = 0.0; ///< G_m t_m [N/m], >= 0
    double compliance_ratio = 0.0;         ///< c [-], in [0, 10]
    double reference_modulus = 0.0;        ///< G_ref [Pa], > 0 if c > 0
    double strain_radius_ratio = 0.8;      ///< r_eq / R [-], (0, 1]
    double recorded_radius_ratio = 0.8;    ///< r / R of the series [-]
    double radius = 0.025;                 ///< specimen radius R [m]

    /** @brief InputError naming the member, its value and the range. */
    void validate() const;
  };

  /** @brief The series as the apparatus of `chain` would have read it. */
  coupling::TwistSeries
  apply_measurement_chain(const coupling::TwistSeries &soil,
                          const MeasurementChain &chain);
} // namespace torshear::gap

#endif
