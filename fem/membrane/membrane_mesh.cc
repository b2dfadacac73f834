// The membrane's surface mesh and the flat arrays its explicit kernel runs on.
#include "fem/membrane/membrane_mesh.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/tria_description.h>

#include <cmath>
#include <limits>

namespace torshear::fem
{
  void make_cylinder_surface(const CylinderSurface &g,
                             dealii::Triangulation<2, 3> &triangulation)
  {
    const unsigned int na = g.n_around, nz = g.n_along;
    std::vector<dealii::Point<3>> vertices;
    vertices.reserve(na * (nz + 1));
    for (unsigned int k = 0; k <= nz; ++k)
      for (unsigned int i = 0; i < na; ++i)
        {
          const double phi = 2.0 * M_PI * i / na;
          vertices.emplace_back(g.radius * std::cos(phi),
                                g.radius * std::sin(phi),
                                g.z_bottom + g.height * k / nz);
        }
    std::vector<dealii::CellData<2>> cells(na * nz);
    for (unsigned int k = 0; k < nz; ++k)
      for (unsigned int i = 0; i < na; ++i)
        {
          // lexicographic: xi_1 around (e_phi), xi_2 up (e_z), so that the
          // normal t1 x t2 = e_phi x e_z points outwards
          auto &c = cells[k * na + i].vertices;
          const unsigned int i1 = (i + 1) % na;
          c[0] = k * na + i;
          c[1] = k * na + i1;
          c[2] = (k + 1) * na + i;
          c[3] = (k + 1) * na + i1;
        }
    triangulation.create_triangulation(vertices, cells, dealii::SubCellData());
  }

  namespace
  {
    void add_frame(const dealii::FEValues<2, 3> &fv, const unsigned int q,
                   std::array<double, 9> &frame)
    {
      const dealii::Tensor<1, 3> n = fv.normal_vector(q);
      dealii::Tensor<1, 3> t1;
      for (unsigned int d = 0; d < 3; ++d)
        t1[d] = fv.jacobian(q)[d][0];
      t1 /= t1.norm();
      const dealii::Tensor<1, 3> t2 = dealii::cross_product_3d(n, t1);
      for (unsigned int d = 0; d < 3; ++d)
        {
          frame[d] = t1[d];
          frame[3 + d] = t2[d];
          frame[6 + d] = n[d];
        }
    }
  } // namespace

  MembraneKernelData
  make_kernel_data(const dealii::Triangulation<2, 3> &triangulation)
  {
    MembraneKernelData k;
    k.n_nodes = triangulation.n_vertices();
    for (const auto &p : triangulation.get_vertices())
      {
        k.x0.push_back(p[0]);
        k.y0.push_back(p[1]);
        k.z0.push_back(p[2]);
      }
    // FE_Q(1): shape function a belongs to the cell's vertex a
    const dealii::FE_Q<2, 3> fe(1);
    const dealii::QGauss<2> quadrature(2);
    const dealii::MappingQ1<2, 3> mapping;
    dealii::FEValues<2, 3> fv(mapping, fe, quadrature,
                              dealii::update_values | dealii::update_gradients |
                                dealii::update_JxW_values |
                                dealii::update_normal_vectors |
                                dealii::update_jacobians);
    k.min_edge = std::numeric_limits<double>::max();
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        fv.reinit(cell);
        std::array<unsigned int, 4> nodes;
        for (unsigned int a = 0; a < 4; ++a)
          nodes[a] = cell->vertex_index(a);
        k.cells.push_back(nodes);
        for (unsigned int l = 0; l < cell->n_lines(); ++l)
          k.min_edge = std::min(k.min_edge, cell->line(l)->diameter());
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          {
            k.jxw.push_back(fv.JxW(q));
            std::array<double, 4> shape;
            std::array<double, 9> frame;
            add_frame(fv, q, frame);
            k.frame.push_back(frame);
            std::array<double, 8> gradient;
            for (unsigned int a = 0; a < 4; ++a)
              {
                shape[a] = fv.shape_value(a, q);
                const auto g = fv.shape_grad(a, q);
                for (unsigned int t = 0; t < 2; ++t)
                  gradient[2 * a + t] = g[0] * frame[3 * t] +
                                        g[1] * frame[3 * t + 1] +
                                        g[2] * frame[3 * t + 2];
              }
            k.shape.push_back(shape);
            k.gradient.push_back(gradient);
          }
      }
    return k;
  }
} // namespace torshear::fem
