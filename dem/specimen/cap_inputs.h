#ifndef TORSHEAR_DEM_SPECIMEN_CAP_INPUTS_H
#define TORSHEAR_DEM_SPECIMEN_CAP_INPUTS_H

#include <deal.II/base/parameter_handler.h>

namespace torshear::dem
{
  /**
   * @brief The elastic cap ('specimen/phase 2/fe cap', with 'cap' = fe;
   * docs/theory/cap.md): a solid cylinder of the specimen's radius and this
   * height between the drive (its top face) and the glued band (its lower
   * face). Its torsional stiffness comes from a deal.II 3D linear-elastic
   * solve (fem/elastic_torsion_3d.h, in coupling/torsion, which dem/ does
   * not include) and drives the cap's rigid body through a spring
   * (MotionGroup::drive_stiffness). The defaults are a typical aluminium
   * top cap; set them to the apparatus's.
   */
  struct FeCapInputs
  {
    double height = 0.02;          ///< between drive and band [m]
    double young_modulus = 68.9e9; ///< aluminium 6061-T6 (ASM) [Pa]
    double poisson_ratio = 0.33;   ///< [-]
    unsigned int degree = 2;       ///< Q_p elements [-]
    unsigned int refinements = 2;  ///< global refinements of the mesh [-]
    /// K = T / theta of the solve, set by coupling/torsion before the
    /// twist (0: not solved yet) [N m/rad]
    double torsional_stiffness = 0.0;

    static void declare(dealii::ParameterHandler &prm);
    void parse(dealii::ParameterHandler &prm);
  };
} // namespace torshear::dem

#endif
