#include "fem/elastic_torsion_3d.h"

#include "fem/linear_algebra.h"

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <array>

namespace torshear::fem
{
  using namespace dealii;

  namespace internal
  {
    /** Small rigid rotation about the x axis: u = theta (0, -z, y). */
    class Rotation : public Function<3>
    {
    public:
      explicit Rotation(const double theta)
        : Function<3>(3)
        , theta_(theta)
      {}
      double value(const Point<3> &p, const unsigned int c) const override
      {
        return c == 0 ? 0.0 : (c == 1 ? -theta_ * p[2] : theta_ * p[1]);
      }

    private:
      double theta_;
    };

    /** K of isotropic linear elasticity, sigma = lambda tr(eps) I + 2 G eps,
     *  with the constraints applied. */
    void assemble_elasticity(const MappingQ<3> &mapping,
                             const DoFHandler<3> &dof,
                             const AffineConstraints<double> &constraints,
                             const double g, const double lambda,
                             LA::MPI::SparseMatrix &k, LA::MPI::Vector &rhs)
    {
      const auto &fe = dof.get_fe();
      const QGauss<3> quadrature(fe.degree + 1);
      FEValues<3> fv(mapping, fe, quadrature,
                     update_gradients | update_JxW_values);
      const unsigned int n = fe.n_dofs_per_cell();
      FullMatrix<double> cell_matrix(n, n);
      Vector<double> cell_rhs(n);
      std::vector<types::global_dof_index> dofs(n);
      for (const auto &cell : dof.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            cell_matrix = 0.0;
            cell_rhs = 0.0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              for (unsigned int i = 0; i < n; ++i)
                {
                  const unsigned int ci = fe.system_to_component_index(i).first;
                  const Tensor<1, 3> gi = fv.shape_grad(i, q);
                  for (unsigned int j = 0; j < n; ++j)
                    {
                      const unsigned int cj =
                        fe.system_to_component_index(j).first;
                      const Tensor<1, 3> gj = fv.shape_grad(j, q);
                      cell_matrix(i, j) +=
                        (lambda * gi[ci] * gj[cj] + g * gi[cj] * gj[ci] +
                         (ci == cj ? g * (gi * gj) : 0.0)) *
                        fv.JxW(q);
                    }
                }
            cell->get_dof_indices(dofs);
            constraints.distribute_local_to_global(cell_matrix, cell_rhs, dofs,
                                                   k, rhs);
          }
      k.compress(VectorOperation::add);
      rhs.compress(VectorOperation::add);
    }

    /** T = int sigma(u) : grad(w), w the unit rotation of the top-face dofs,
     *  and J = int r^2 dV / L; both summed over the ranks. */
    std::array<double, 2> top_face_torque(const MappingQ<3> &mapping,
                                          const DoFHandler<3> &dof,
                                          const LA::MPI::Vector &ug,
                                          const LA::MPI::Vector &wg,
                                          const double g, const double lambda,
                                          const double length, MPI_Comm comm)
    {
      const auto &fe = dof.get_fe();
      const QGauss<3> quadrature(fe.degree + 1);
      FEValues<3> fv2(mapping, fe, quadrature,
                      update_gradients | update_JxW_values |
                        update_quadrature_points);
      std::vector<std::vector<Tensor<1, 3>>> du(quadrature.size(),
                                                std::vector<Tensor<1, 3>>(3)),
        dw(quadrature.size(), std::vector<Tensor<1, 3>>(3));
      double torque = 0.0, j_local = 0.0;
      for (const auto &cell : dof.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv2.reinit(cell);
            fv2.get_function_gradients(ug, du);
            fv2.get_function_gradients(wg, dw);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                double div = 0.0;
                for (unsigned int c = 0; c < 3; ++c)
                  div += du[q][c][c];
                for (unsigned int a = 0; a < 3; ++a)
                  for (unsigned int b = 0; b < 3; ++b)
                    {
                      const double eps = 0.5 * (du[q][a][b] + du[q][b][a]);
                      const double sigma =
                        2.0 * g * eps + (a == b ? lambda * div : 0.0);
                      torque += sigma * dw[q][a][b] * fv2.JxW(q);
                    }
                const Point<3> &x = fv2.quadrature_point(q);
                j_local += (x[1] * x[1] + x[2] * x[2]) * fv2.JxW(q) / length;
              }
          }
      return {{Utilities::MPI::sum(torque, comm),
               Utilities::MPI::sum(j_local, comm)}};
    }
  } // namespace internal

  Torsion3dResult elastic_torsion_3d(const double radius, const double length,
                                     const double g, const double nu,
                                     const double theta,
                                     const unsigned int degree,
                                     const unsigned int refinements,
                                     MPI_Comm comm)
  {
    parallel::distributed::Triangulation<3> tria(comm);
    // axis along x from -L/2 (id 1, fixed) to +L/2 (id 2, rotated)
    GridGenerator::cylinder(tria, radius, 0.5 * length);
    tria.refine_global(refinements);
    const MappingQ<3> mapping(degree);
    const FESystem<3> fe(FE_Q<3>(degree), 3);
    DoFHandler<3> dof(tria);
    dof.distribute_dofs(fe);
    const IndexSet owned = dof.locally_owned_dofs();
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(dof, relevant);

    AffineConstraints<double> constraints(relevant);
    VectorTools::interpolate_boundary_values(mapping, dof, 1,
                                             Functions::ZeroFunction<3>(3),
                                             constraints);
    VectorTools::interpolate_boundary_values(mapping, dof, 2,
                                             internal::Rotation(theta),
                                             constraints);
    constraints.close();
    // virtual rigid rotation of the top face (unit angle), zero elsewhere
    AffineConstraints<double> top(relevant);
    VectorTools::interpolate_boundary_values(mapping, dof, 2,
                                             internal::Rotation(1.0), top);
    top.close();

    DynamicSparsityPattern dsp(relevant);
    DoFTools::make_sparsity_pattern(dof, dsp, constraints, false);
    SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, relevant);
    LA::MPI::SparseMatrix k;
    k.reinit(owned, owned, dsp, comm);
    LA::MPI::Vector rhs(owned, comm), u(owned, comm);

    const double lambda = 2.0 * g * nu / (1.0 - 2.0 * nu);
    internal::assemble_elasticity(mapping, dof, constraints, g, lambda, k, rhs);
    SolverControl control(5000, 1e-12 * rhs.l2_norm());
    LA::SolverCG cg(control, comm);
    LA::MPI::PreconditionAMG amg;
    LA::MPI::PreconditionAMG::AdditionalData data;
    data.symmetric_operator = true;
    amg.initialize(k, data);
    cg.solve(k, u, rhs, amg);
    constraints.distribute(u);

    LA::MPI::Vector w_owned(owned, comm);
    top.distribute(w_owned);
    LA::MPI::Vector ug(owned, relevant, comm), wg(owned, relevant, comm);
    ug = u;
    wg = w_owned;
    const auto torque_and_j =
      internal::top_face_torque(mapping, dof, ug, wg, g, lambda, length, comm);
    return {torque_and_j[0], double(dof.n_dofs()), torque_and_j[1]};
  }
} // namespace torshear::fem
