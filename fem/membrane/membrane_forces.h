#ifndef TORSHEAR_FEM_MEMBRANE_MEMBRANE_FORCES_H
#define TORSHEAR_FEM_MEMBRANE_MEMBRANE_FORCES_H

#include "fem/membrane/membrane_material.h"
#include "fem/membrane/membrane_mesh.h"

#include <vector>

namespace torshear::fem
{
  /** @brief A 3-vector per node, one contiguous array per component. */
  struct NodalVectors
  {
    std::vector<double> x, y, z;
    void assign(const unsigned int n, const double value = 0.0)
    {
      x.assign(n, value);
      y.assign(n, value);
      z.assign(n, value);
    }
  };

  /**
   * @brief Adds the membrane's internal nodal forces at the current
   * positions: f_a -= t sum_q (F S) dN_a/dX JxW, F = sum_a x_a (x) dN_a/dX,
   * E = (F^T F - P) / 2 (docs/theory/membrane.md, eq. 3).
   */
  void add_internal_forces(const MembraneKernelData &kernel,
                           const SvkMembraneMaterial &material,
                           const NodalVectors &position, NodalVectors &force);

  /**
   * @brief Adds a follower pressure p on the outer face (p > 0 pushes
   * inwards, as the cell pressure does): f_a -= p sum_q N_a (F T1 x F T2)
   * JxW, on the current, deformed area (eq. 4).
   */
  void add_pressure_forces(const MembraneKernelData &kernel, double pressure,
                           const NodalVectors &position, NodalVectors &force);

  /** @brief Row-sum lumped masses rho t sum_q N_a JxW [kg]. */
  std::vector<double> lumped_masses(const MembraneKernelData &kernel,
                                    const SvkMembraneMaterial &material);

  /**
   * @brief Membrane forces per unit deformed length n = t/J F S F^T (N/m)
   * averaged over each cell's quadrature points, in cylindrical components
   * about the z axis: hoop, axial and in-plane shear (phi-z).
   */
  struct CellMembraneForce
  {
    double hoop, axial, shear; ///< [N/m]
  };
  std::vector<CellMembraneForce>
  cell_membrane_forces(const MembraneKernelData &kernel,
                       const SvkMembraneMaterial &material,
                       const NodalVectors &position);

  /**
   * @brief Volume enclosed by the deformed cylinder and the planes of its
   * ends, 1/2 int (x n_x + y n_y) da [m^3]; with the pressure it gives the
   * load's potential p V (the energy balance of docs/theory/membrane.md).
   */
  double enclosed_volume(const MembraneKernelData &kernel,
                         const NodalVectors &position);

  /** @brief The elastic strain energy t/2 int S:E dA [J]. */
  double strain_energy(const MembraneKernelData &kernel,
                       const SvkMembraneMaterial &material,
                       const NodalVectors &position);
} // namespace torshear::fem

#endif
