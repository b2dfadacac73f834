#ifndef TORSHEAR_FEM_MEMBRANE_MEMBRANE_MESH_H
#define TORSHEAR_FEM_MEMBRANE_MEMBRANE_MESH_H

#include <deal.II/grid/tria.h>

#include <array>
#include <vector>

namespace torshear::fem
{
  /** @brief The cylindrical surface of the membrane. SI units. */
  struct CylinderSurface
  {
    double radius = 0.025;      ///< [m]
    double z_bottom = 0.0;      ///< lower edge [m]
    double height = 0.1;        ///< [m]
    unsigned int n_around = 64; ///< cells around [-]
    unsigned int n_along = 40;  ///< cells along the height [-]
  };

  /**
   * @brief The cylinder as a deal.II surface mesh (dim 2, spacedim 3) of
   * bilinear quadrilaterals whose normal points outwards (the cell
   * pressure's face). Vertex (i, k) is at angle 2 pi i / n_around and
   * height z_bottom + k H / n_along.
   */
  void make_cylinder_surface(const CylinderSurface &geometry,
                             dealii::Triangulation<2, 3> &triangulation);

  /**
   * @brief What the explicit membrane kernel needs of the mesh, in flat
   * arrays (no deal.II object in the time loop): per node its reference
   * position and per cell its four nodes, and per quadrature point (4 per
   * cell, 2x2 Gauss) the weight J x w, the shape values, the surface
   * gradients in the reference tangent basis, G_a,alpha = dN_a/dX . T_alpha
   * (two per node), and that basis T1, T2 with the unit normal N
   * (T1 x T2 = N).
   *
   * Nodes and cells are numbered globally (deal.II's vertex and active cell
   * indices). A domain decomposition keeps this layout: a rank holds the
   * cells it owns and the nodes they touch, nodal forces of shared nodes
   * are summed across ranks (docs/theory/membrane.md, "Distributed").
   */
  struct MembraneKernelData
  {
    static constexpr unsigned int nodes_per_cell = 4;
    static constexpr unsigned int q_per_cell = 4;
    unsigned int n_nodes = 0;
    std::vector<double> x0, y0, z0;                 ///< reference positions [m]
    std::vector<std::array<unsigned int, 4>> cells; ///< node ids per cell
    std::vector<double> jxw;                        ///< per q point [m^2]
    std::vector<std::array<double, 4>> shape;       ///< N_a per q point
    std::vector<std::array<double, 8>> gradient;    ///< G_a,alpha [1/m]
    std::vector<std::array<double, 9>> frame;       ///< T1, T2, N per q
    double min_edge = 0.0;                          ///< shortest edge [m]
  };

  /** @brief The kernel data of a Q1 surface mesh (deal.II FEValues once). */
  MembraneKernelData
  make_kernel_data(const dealii::Triangulation<2, 3> &triangulation);
} // namespace torshear::fem

#endif
