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

  TorsionSolver::TorsionSolver(const FemParameters &parameters,
                               MPI_Comm communicator)
    : parameters_(parameters)
    , communicator_(communicator)
    , law_(parameters.law, parameters.reference_strain, parameters.curvature)
    , triangulation_(communicator)
    , fe_(parameters.degree)
    , dof_handler_(triangulation_)
    , quadrature_(parameters.degree + 3) // exact for r^3 times polynomials
  {
    parameters_.validate();
    setup();
  }

  double TorsionSolver::g0_at(const double z) const
  {
    // eq. (5): G0 = G_ref (p'/p_ref)^n, p' = p_c + gamma_d (1 + 2 K0)/3 (H - z)
    const auto &p = parameters_;
    if (p.pressure_exponent == 0.0)
      return p.shear_modulus;
    const double mean_stress =
      p.confining_pressure + p.unit_weight *
                               (1.0 + 2.0 * p.earth_pressure_coefficient) /
                               3.0 * (p.height - z);
    return p.shear_modulus *
           std::pow(mean_stress / p.reference_pressure, p.pressure_exponent);
  }

  bool TorsionSolver::in_top_set(const Point<2> &x) const
  {
    return x[1] >= parameters_.height - parameters_.band_height -
                     1e-12 * parameters_.height;
  }

  void TorsionSolver::setup()
  {
    const auto &p = parameters_;
    const double wall = p.radius - p.inner_radius;
    // near-square cells, with a cell boundary at the lower edge of the
    // rigid top band so that the band is exactly its height
    auto cells = [&](const double length) {
      return static_cast<unsigned int>(
        std::clamp(std::round(length / wall), 1.0, 64.0));
    };
    std::vector<std::vector<double>> steps(2);
    steps[0] = {wall};
    const double free_height = p.height - p.band_height;
    for (unsigned int k = 0, n = cells(free_height); k < n; ++k)
      steps[1].push_back(free_height / n);
    if (p.band_height > 0.0)
      for (unsigned int k = 0, n = cells(p.band_height); k < n; ++k)
        steps[1].push_back(p.band_height / n);
    GridGenerator::subdivided_hyper_rectangle(triangulation_, steps,
                                              Point<2>(p.inner_radius, 0.0),
                                              Point<2>(p.radius, p.height),
                                              true);
    triangulation_.refine_global(p.refinements);
    dof_handler_.distribute_dofs(fe_);
    owned_ = dof_handler_.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler_, relevant_);
    make_constraints();

    DynamicSparsityPattern dsp(relevant_);
    DoFTools::make_sparsity_pattern(dof_handler_, dsp, zero_constraints_,
                                    false);
    SparsityTools::distribute_sparsity_pattern(dsp, owned_, communicator_,
                                               relevant_);
    matrix_.reinit(owned_, owned_, dsp, communicator_);
    solution_.reinit(owned_, communicator_);
    update_.reinit(owned_, communicator_);
    rhs_.reinit(owned_, communicator_);
    ghosted_.reinit(owned_, relevant_, communicator_);
    LA::MPI::Vector indicator(owned_, communicator_);
    for (const auto i : top_dofs_)
      if (owned_.is_element(i))
        indicator(i) = 1.0;
    indicator.compress(VectorOperation::insert);
    top_indicator_.reinit(owned_, relevant_, communicator_);
    top_indicator_ = indicator;

    FEValues<2> fe_values(fe_, quadrature_, update_quadrature_points);
    for (const auto &cell : triangulation_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          history_.initialize(cell, quadrature_.size());
          fe_values.reinit(cell);
          auto h = history_.get_data(cell);
          for (unsigned int q = 0; q < quadrature_.size(); ++q)
            h[q]->g0 = g0_at(fe_values.quadrature_point(q)[1]);
        }
  }

  void TorsionSolver::make_constraints()
  {
    std::map<types::global_dof_index, Point<2>> support;
    DoFTools::map_dofs_to_support_points(MappingQ1<2>(), dof_handler_, support);
    zero_constraints_.clear();
    zero_constraints_.reinit(relevant_);
    DoFTools::make_hanging_node_constraints(dof_handler_, zero_constraints_);
    for (const auto &[dof, x] : support)
      {
        if (x[1] <= 1e-12 * parameters_.height)
          base_dofs_.push_back(dof);
        else if (in_top_set(x))
          top_dofs_.push_back(dof);
        else
          continue;
        zero_constraints_.add_line(dof);
      }
    zero_constraints_.close();
  }

  void TorsionSolver::set_dirichlet_values(const double theta)
  {
    for (const auto i : base_dofs_)
      if (owned_.is_element(i))
        solution_(i) = 0.0;
    for (const auto i : top_dofs_)
      if (owned_.is_element(i))
        solution_(i) = theta;
    solution_.compress(VectorOperation::insert);
  }

  double TorsionSolver::assemble(const bool with_matrix)
  {
    ghosted_ = solution_;
    if (with_matrix)
      matrix_ = 0.0;
    rhs_ = 0.0;
    FEValues<2> fe_values(fe_, quadrature_,
                          update_values | update_gradients |
                            update_quadrature_points | update_JxW_values);
    const unsigned int n = fe_.n_dofs_per_cell(), nq = quadrature_.size();
    FullMatrix<double> cell_matrix(n, n);
    Vector<double> cell_rhs(n);
    std::vector<Tensor<1, 2>> grads(nq);
    std::vector<types::global_dof_index> dofs(n);
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values.get_function_gradients(ghosted_, grads);
          const auto h = history_.get_data(cell);
          cell_matrix = 0.0;
          cell_rhs = 0.0;
          for (unsigned int q = 0; q < nq; ++q)
            {
              const Point<2> &x = fe_values.quadrature_point(q);
              const double r = x[0];
              // eq. (2): gamma = (gamma_r_theta, gamma_theta_z) = r grad psi
              const double s[2] = {r * grads[q][0], r * grads[q][1]};
              double t[2], c[4];
              law_.evaluate(*h[q], s, t, c);
              const double w = 2.0 * M_PI * r * fe_values.JxW(q);
              const double f = source_ != nullptr ?
                                 2.0 * M_PI * r * r * r * source_->value(x) *
                                   fe_values.JxW(q) :
                                 0.0;
              for (unsigned int i = 0; i < n; ++i)
                {
                  const Tensor<1, 2> bi = r * fe_values.shape_grad(i, q);
                  // eq. (3): residual -(int tau . B_i) + source
                  cell_rhs(i) -= (bi[0] * t[0] + bi[1] * t[1]) * w;
                  cell_rhs(i) += f * fe_values.shape_value(i, q);
                  if (with_matrix)
                    for (unsigned int j = 0; j < n; ++j)
                      {
                        const Tensor<1, 2> bj = r * fe_values.shape_grad(j, q);
                        cell_matrix(i, j) +=
                          (bi[0] * (c[0] * bj[0] + c[1] * bj[1]) +
                           bi[1] * (c[2] * bj[0] + c[3] * bj[1])) *
                          w;
                      }
                }
            }
          cell->get_dof_indices(dofs);
          if (with_matrix)
            zero_constraints_.distribute_local_to_global(cell_matrix, cell_rhs,
                                                         dofs, matrix_, rhs_);
          else
            zero_constraints_.distribute_local_to_global(cell_rhs, dofs, rhs_);
        }
    if (with_matrix)
      matrix_.compress(VectorOperation::add);
    rhs_.compress(VectorOperation::add);
    return rhs_.l2_norm();
  }

  void TorsionSolver::solve_linear_system()
  {
    SolverControl control(2000, 1e-13 * rhs_.l2_norm());
    LA::SolverCG cg(control, communicator_);
    LA::MPI::PreconditionAMG amg;
    LA::MPI::PreconditionAMG::AdditionalData data;
    data.symmetric_operator = true;
    amg.initialize(matrix_, data);
    update_ = 0.0;
    cg.solve(matrix_, update_, rhs_, amg);
    zero_constraints_.distribute(update_);
  }

  void TorsionSolver::solve_twist(const double theta, const unsigned int step)
  {
    theta_ = theta;
    set_dirichlet_values(theta);
    residuals_.clear();
    double r = assemble(true);
    residuals_.push_back(r);
    const double r0 = r;
    unsigned int it = 0;
    bool stalled = false; // the update no longer changes the solution
    while (r > parameters_.newton_tolerance * r0 && r > 0.0 && !stalled)
      {
        if (it++ == parameters_.newton_max_iterations)
          {
            std::ostringstream m;
            m << "Newton did not converge at load step " << step
              << " (top twist " << theta << " rad); residual history:";
            for (const double v : residuals_)
              m << ' ' << v;
            m << ". Lower the load increment ('continuum/loading/steps per "
                 "cycle') or the amplitude.";
            throw ConvergenceError(m.str());
          }
        solve_linear_system();
        // backtracking line search on the residual norm
        LA::MPI::Vector old = solution_;
        double alpha = 1.0, r_new = 0.0;
        for (unsigned int ls = 0; ls < 12; ++ls, alpha *= 0.5)
          {
            solution_ = old;
            solution_.add(alpha, update_);
            r_new = assemble(false);
            if (r_new < r)
              break;
          }
        r = assemble(true);
        residuals_.push_back(r);
        // round-off floor: the applied update is below 1e-13 of the twist
        // scale, so further iterations cannot reduce the residual
        twist_scale_ = std::max(twist_scale_, std::abs(theta));
        const double scale =
          std::max({twist_scale_, solution_.linfty_norm(), 1e-300});
        stalled = alpha * update_.linfty_norm() <= 1e-13 * scale;
      }
    commit_history();
  }

  double TorsionSolver::solve_torque(const double target,
                                     const unsigned int step)
  {
    // Secant iteration on the twist; trial solves start from the committed
    // history, which only the final solve commits.
    const auto saved = save_history();
    double theta_a = theta_, t_a = torque();
    const double k0 = g0_at(0.5 * parameters_.height) *
                      parameters_.polar_moment() / parameters_.height;
    double theta_b = theta_a + (target - t_a) / k0;
    for (unsigned int it = 0; it < 60; ++it)
      {
        restore_history(saved);
        solve_twist(theta_b, step);
        const double t_b = torque();
        if (std::abs(t_b - target) <= 1e-10 * std::abs(target) + 1e-300)
          return theta_b;
        const double slope = (t_b - t_a) / (theta_b - theta_a);
        theta_a = theta_b;
        t_a = t_b;
        theta_b += (target - t_b) / (slope > 0.0 ? slope : k0);
      }
    throw ConvergenceError("torque control did not converge at load step " +
                           std::to_string(step) + " (torque " +
                           std::to_string(target) + " N m).");
  }

  std::vector<QuadratureHistory> TorsionSolver::save_history() const
  {
    std::vector<QuadratureHistory> copy;
    for (const auto &cell : triangulation_.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &h : history_.get_data(cell))
          copy.push_back(*h);
    return copy;
  }

  void
  TorsionSolver::restore_history(const std::vector<QuadratureHistory> &copy)
  {
    std::size_t k = 0;
    for (const auto &cell : triangulation_.active_cell_iterators())
      if (cell->is_locally_owned())
        for (auto &h : history_.get_data(cell))
          *h = copy[k++];
  }

  void TorsionSolver::commit_history()
  {
    ghosted_ = solution_;
    FEValues<2> fe_values(fe_, quadrature_,
                          update_gradients | update_quadrature_points);
    std::vector<Tensor<1, 2>> grads(quadrature_.size());
    for (const auto &cell : dof_handler_.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values.get_function_gradients(ghosted_, grads);
          auto h = history_.get_data(cell);
          for (unsigned int q = 0; q < quadrature_.size(); ++q)
            {
              const double r = fe_values.quadrature_point(q)[0];
              const double s[2] = {r * grads[q][0], r * grads[q][1]};
              law_.commit(*h[q], s);
            }
        }
  }
} // namespace torshear::fem
