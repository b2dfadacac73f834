#ifndef TORSHEAR_FEM_LINEAR_ALGEBRA_H
#define TORSHEAR_FEM_LINEAR_ALGEBRA_H

#include <deal.II/lac/generic_linear_algebra.h>

namespace torshear::fem
{
  /** The one linear algebra backend of fem/: PETSc (MPI). */
  namespace LA = dealii::LinearAlgebraPETSc;
} // namespace torshear::fem

#endif
