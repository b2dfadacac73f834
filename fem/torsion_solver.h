#ifndef TORSHEAR_FEM_TORSION_SOLVER_H
#define TORSHEAR_FEM_TORSION_SOLVER_H

#include "fem/fem_parameters.h"
#include "fem/linear_algebra.h"
#include "fem/quadrature_history.h"
#include "fem/shear_stress_law.h"

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/quadrature_point_data.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/affine_constraints.h>

#include <string>
#include <utility>
#include <vector>

namespace torshear::fem
{
  /**
   * @brief Axisymmetric torsion of a (hollow) cylinder in the rotation field
   * psi = u_theta / r on the meridian half-plane, weak form with weight
   * r^3 (docs/theory/continuum_torsion.md): fixed base, rigid top band with
   * prescribed twist (or torque by an outer secant iteration), free sides.
   * Distributed triangulation, PETSc CG + BoomerAMG, Newton with line search.
   */
  class TorsionSolver
  {
  public:
    TorsionSolver(const FemParameters &parameters, MPI_Comm communicator);

    /** @brief Quasi-static step to top twist theta [rad]; commits history. */
    void solve_twist(double theta, unsigned int step = 0);

    /** @brief Step to top torque [N m]; returns the twist [rad]. */
    double solve_torque(double torque, unsigned int step = 0);

    /** @brief Reaction torque of the top band [N m], eq. (12). */
    double torque() const;
    double twist() const { return theta_; }

    /**
     * @brief Linear problem with a source and general Dirichlet data on
     * z = 0 and z = H (manufactured solutions; elastic law only):
     * -div(G r^3 grad psi) = r^3 f.
     */
    void solve_manufactured(const dealii::Function<2> &exact,
                            const dealii::Function<2> &source);

    /** @brief r^3-weighted L2 and H1-seminorm errors against `exact`. */
    std::pair<double, double> errors(const dealii::Function<2> &exact) const;

    struct HeightProfile
    {
      std::vector<double> z, twist, gamma; ///< [m], [rad], [-] at r_rep
    };
    /** @brief psi and r d psi / dz at r = r_rep R on n + 1 heights. */
    HeightProfile height_profile(unsigned int n) const;

    struct RadialProfile
    {
      std::vector<double> r, tau, cumulative_torque; ///< [m], [Pa], [N m]
    };
    /** @brief tau_theta_z(r) and T(r) = 2 pi int tau r^2 dr at height z. */
    RadialProfile radial_profile(double z, unsigned int n) const;

    /** @brief Small-strain modulus at height z, eq. (5) [Pa]. */
    double g0_at(double z) const;

    /** @brief Writes psi as .vtu/.pvtu; returns the .pvtu name. */
    std::string write_vtu(const std::string &directory,
                          unsigned int index) const;

    const ShearStressLaw &law() const { return law_; }
    dealii::types::global_dof_index n_dofs() const
    {
      return dof_handler_.n_dofs();
    }
    const std::vector<double> &residual_history() const { return residuals_; }

  private:
    void setup();
    void make_constraints();
    void set_dirichlet_values(double theta);
    /** Assembles the residual (and the tangent if with_matrix). */
    double assemble(bool with_matrix);
    void solve_linear_system();
    void commit_history();
    /** Deep copies (CellDataStorage holds shared pointers). */
    std::vector<QuadratureHistory> save_history() const;
    void restore_history(const std::vector<QuadratureHistory> &copy);
    bool in_top_set(const dealii::Point<2> &p) const;
    /** Value and gradient of psi at points (MPI: averaged over owners). */
    void evaluate(const std::vector<dealii::Point<2>> &points,
                  std::vector<double> &values,
                  std::vector<dealii::Tensor<1, 2>> &gradients) const;

    FemParameters parameters_;
    MPI_Comm communicator_;
    ShearStressLaw law_;
    dealii::parallel::distributed::Triangulation<2> triangulation_;
    dealii::FE_Q<2> fe_;
    dealii::DoFHandler<2> dof_handler_;
    dealii::QGauss<2> quadrature_;
    dealii::IndexSet owned_, relevant_;
    dealii::AffineConstraints<double> zero_constraints_;
    std::vector<dealii::types::global_dof_index> base_dofs_, top_dofs_;
    LA::MPI::SparseMatrix matrix_;
    LA::MPI::Vector solution_, update_, rhs_; // owned
    LA::MPI::Vector ghosted_, top_indicator_; // ghosted
    dealii::CellDataStorage<typename dealii::Triangulation<2>::cell_iterator,
                            QuadratureHistory>
      history_;
    const dealii::Function<2> *source_ = nullptr;
    double theta_ = 0.0;
    double twist_scale_ = 0.0; ///< largest |twist| applied so far [rad]
    std::vector<double> residuals_;
  };
} // namespace torshear::fem

#endif
