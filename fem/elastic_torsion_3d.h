#ifndef TORSHEAR_FEM_ELASTIC_TORSION_3D_H
#define TORSHEAR_FEM_ELASTIC_TORSION_3D_H

#include <deal.II/base/mpi.h>

namespace torshear::fem
{
  /** @brief Result of the 3D cross-check. */
  struct Torsion3dResult
  {
    double torque;       ///< reaction torque on the top face [N m]
    double n_dofs;       ///< [-]
    double polar_moment; ///< J of the discrete cross-section, int r^2 dA / L
  };

  /**
   * @brief Full 3D isotropic linear elasticity of a solid cylinder (radius R,
   * length L, shear modulus G, Poisson ratio nu), base fixed, top face
   * rotated rigidly by theta about the axis (docs/verification/
   * continuum_torsion.md). Vector Q_p elements on deal.II's cylinder mesh
   * with a cylindrical manifold and a Q_p mapping; reaction torque from the
   * virtual work of the stresses on a rigid rotation of the top face.
   */
  Torsion3dResult elastic_torsion_3d(double radius, double length,
                                     double shear_modulus, double poisson_ratio,
                                     double theta, unsigned int degree,
                                     unsigned int refinements, MPI_Comm comm);
} // namespace torshear::fem

#endif
