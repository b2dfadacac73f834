// TorsionSolver's measurements of a solved state: the torque, point values,
// the profiles along the height and the radius, the manufactured-solution
// check and the VTU output (the solve itself: fem/torsion_solver.cc).
#include "fem/torsion_solver.h"

#include "fem/fem_errors.h"

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace torshear::fem
{
  using namespace dealii;

  double TorsionSolver::torque() const
  {
    // eq. (12): virtual work of the stresses on the rigid-band rotation
    LA::MPI::Vector psi(owned_, relevant_, communicator_);
    psi = solution_;
    FEValues<2> fe_values(fe_, quadrature_,
                          update_gradients | update_quadrature_points |
                            update_JxW_values);
    const unsigned int nq = quadrature_.size();
    std::vector<Tensor<1, 2>> grads(nq), top(nq);
    double t_local = 0.0;
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values.get_function_gradients(psi, grads);
          fe_values.get_function_gradients(top_indicator_, top);
          const auto h = history_.get_data(cell);
          for (unsigned int q = 0; q < nq; ++q)
            {
              const double r = fe_values.quadrature_point(q)[0];
              const double s[2] = {r * grads[q][0], r * grads[q][1]};
              double t[2], c[4];
              law_.evaluate(*h[q], s, t, c);
              t_local += (t[0] * r * top[q][0] + t[1] * r * top[q][1]) * 2.0 *
                         M_PI * r * fe_values.JxW(q);
            }
        }
    return Utilities::MPI::sum(t_local, communicator_);
  }

  void TorsionSolver::evaluate(const std::vector<Point<2>> &points,
                               std::vector<double> &values,
                               std::vector<Tensor<1, 2>> &gradients) const
  {
    LA::MPI::Vector psi(owned_, relevant_, communicator_);
    psi = solution_;
    const std::size_t m = points.size();
    std::vector<double> buffer(4 * m, 0.0); // value, grad r, grad z, count
    for (std::size_t k = 0; k < m; ++k)
      for (const auto &cell : dof_handler_.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          const Point<2> lo = cell->vertex(0), hi = cell->vertex(3);
          const Point<2> &x = points[k];
          const double eps = 1e-12 * parameters_.height;
          if (x[0] < lo[0] - eps || x[0] > hi[0] + eps || x[1] < lo[1] - eps ||
              x[1] > hi[1] + eps)
            continue;
          const Point<2> unit(
            std::clamp((x[0] - lo[0]) / (hi[0] - lo[0]), 0.0, 1.0),
            std::clamp((x[1] - lo[1]) / (hi[1] - lo[1]), 0.0, 1.0));
          FEValues<2> fv(fe_, Quadrature<2>(std::vector<Point<2>>{unit}),
                         update_values | update_gradients);
          fv.reinit(cell);
          std::vector<double> v(1);
          std::vector<Tensor<1, 2>> g(1);
          fv.get_function_values(psi, v);
          fv.get_function_gradients(psi, g);
          buffer[4 * k] += v[0];
          buffer[4 * k + 1] += g[0][0];
          buffer[4 * k + 2] += g[0][1];
          buffer[4 * k + 3] += 1.0;
        }
    Utilities::MPI::sum(buffer, communicator_, buffer);
    values.resize(m);
    gradients.resize(m);
    for (std::size_t k = 0; k < m; ++k)
      {
        const double c = std::max(buffer[4 * k + 3], 1.0);
        values[k] = buffer[4 * k] / c;
        gradients[k][0] = buffer[4 * k + 1] / c;
        gradients[k][1] = buffer[4 * k + 2] / c;
      }
  }

  TorsionSolver::HeightProfile
  TorsionSolver::height_profile(const unsigned int n) const
  {
    const double r = parameters_.representative_radius * parameters_.radius;
    std::vector<Point<2>> points;
    for (unsigned int k = 0; k <= n; ++k)
      points.emplace_back(r, parameters_.height * k / n);
    std::vector<double> v;
    std::vector<Tensor<1, 2>> g;
    evaluate(points, v, g);
    HeightProfile out;
    for (unsigned int k = 0; k <= n; ++k)
      {
        out.z.push_back(points[k][1]);
        out.twist.push_back(v[k]);
        out.gamma.push_back(r * g[k][1]);
      }
    return out;
  }

  TorsionSolver::RadialProfile
  TorsionSolver::radial_profile(const double z, const unsigned int n) const
  {
    const double ri = parameters_.inner_radius, ro = parameters_.radius;
    std::vector<Point<2>> points;
    for (unsigned int k = 0; k <= n; ++k)
      points.emplace_back(ri + (ro - ri) * k / n, z);
    std::vector<double> v;
    std::vector<Tensor<1, 2>> g;
    evaluate(points, v, g);
    // stress from the law with the history of the nearest quadrature point
    std::vector<double> tau(n + 1, 0.0), count(n + 1, 0.0);
    FEValues<2> fe_values(fe_, quadrature_, update_quadrature_points);
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const Point<2> lo = cell->vertex(0), hi = cell->vertex(3);
          if (z < lo[1] - 1e-12 || z > hi[1] + 1e-12)
            continue;
          fe_values.reinit(cell);
          const auto h = history_.get_data(cell);
          for (unsigned int k = 0; k <= n; ++k)
            {
              const Point<2> &x = points[k];
              if (x[0] < lo[0] - 1e-12 || x[0] > hi[0] + 1e-12)
                continue;
              unsigned int best = 0;
              for (unsigned int q = 1; q < quadrature_.size(); ++q)
                if (x.distance(fe_values.quadrature_point(q)) <
                    x.distance(fe_values.quadrature_point(best)))
                  best = q;
              const double s[2] = {x[0] * g[k][0], x[0] * g[k][1]};
              double t[2], c[4];
              law_.evaluate(*h[best], s, t, c);
              tau[k] += t[1];
              count[k] += 1.0;
            }
        }
    Utilities::MPI::sum(tau, communicator_, tau);
    Utilities::MPI::sum(count, communicator_, count);
    RadialProfile out;
    double cumulative = 0.0;
    for (unsigned int k = 0; k <= n; ++k)
      {
        out.r.push_back(points[k][0]);
        out.tau.push_back(tau[k] / std::max(count[k], 1.0));
        if (k > 0) // trapezoid of 2 pi tau r^2 dr
          cumulative += M_PI *
                        (out.tau[k] * out.r[k] * out.r[k] +
                         out.tau[k - 1] * out.r[k - 1] * out.r[k - 1]) *
                        (out.r[k] - out.r[k - 1]);
        out.cumulative_torque.push_back(cumulative);
      }
    return out;
  }

  void TorsionSolver::solve_manufactured(const Function<2> &exact,
                                         const Function<2> &source)
  {
    LA::MPI::Vector interpolated(owned_, communicator_);
    VectorTools::interpolate(dof_handler_, exact, interpolated);
    for (const auto i : base_dofs_)
      if (owned_.is_element(i))
        solution_(i) = interpolated(i);
    for (const auto i : top_dofs_)
      if (owned_.is_element(i))
        solution_(i) = interpolated(i);
    solution_.compress(VectorOperation::insert);
    source_ = &source;
    assemble(true);
    solve_linear_system();
    solution_.add(1.0, update_);
    source_ = nullptr;
    commit_history();
  }

  std::pair<double, double>
  TorsionSolver::errors(const Function<2> &exact) const
  {
    LA::MPI::Vector psi(owned_, relevant_, communicator_);
    psi = solution_;
    const QGauss<2> q(parameters_.degree + 3);
    FEValues<2> fv(fe_, q,
                   update_values | update_gradients | update_quadrature_points |
                     update_JxW_values);
    std::vector<double> v(q.size());
    std::vector<Tensor<1, 2>> g(q.size());
    double l2 = 0.0, h1 = 0.0;
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fv.reinit(cell);
          fv.get_function_values(psi, v);
          fv.get_function_gradients(psi, g);
          for (unsigned int k = 0; k < q.size(); ++k)
            {
              const Point<2> &x = fv.quadrature_point(k);
              const double w = x[0] * x[0] * x[0] * fv.JxW(k);
              l2 += std::pow(v[k] - exact.value(x), 2) * w;
              h1 += (g[k] - exact.gradient(x)).norm_square() * w;
            }
        }
    return {std::sqrt(Utilities::MPI::sum(l2, communicator_)),
            std::sqrt(Utilities::MPI::sum(h1, communicator_))};
  }

  std::string TorsionSolver::write_vtu(const std::string &directory,
                                       const unsigned int index) const
  {
    LA::MPI::Vector psi(owned_, relevant_, communicator_);
    psi = solution_;
    DataOut<2> data_out;
    data_out.attach_dof_handler(dof_handler_);
    data_out.add_data_vector(psi, "rotation_psi");
    data_out.build_patches(parameters_.degree);
    return data_out.write_vtu_with_pvtu_record(directory + "/", "continuum",
                                               index, communicator_, 4, 0);
  }
} // namespace torshear::fem
