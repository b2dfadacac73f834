#ifndef TORSHEAR_COUPLING_TORSION_FE_CAP_H
#define TORSHEAR_COUPLING_TORSION_FE_CAP_H

#include "dem/specimen/parameters.h"

#include <ostream>

namespace torshear::coupling
{
  /** @brief The FE cap's solve (docs/theory/cap.md). */
  struct FeCapStiffness
  {
    double stiffness = 0.0; ///< K = T / theta of the deal.II solve [N m/rad]
    double analytic = 0.0;  ///< G J / L of the circular cylinder [N m/rad]
    double n_dofs = 0.0;    ///< [-]
  };

  /**
   * @brief The torsional stiffness of the elastic cap: full 3D linear
   * elasticity of a cylinder of `radius` and the cap's height and material
   * (fem/elastic_torsion_3d.h), its lower face (the glued band) held and
   * its top face (the drive) turned rigidly; T / theta is exact for a
   * linear solid.
   */
  FeCapStiffness fe_cap_stiffness(const dem::FeCapInputs &cap, double radius);

  /**
   * @brief `specimen` with fe_cap.torsional_stiffness solved and logged when
   * its cap is the FE cap; unchanged otherwise.
   */
  dem::SpecimenParameters with_fe_cap(const dem::SpecimenParameters &specimen,
                                      double radius, std::ostream &log);
} // namespace torshear::coupling

#endif
