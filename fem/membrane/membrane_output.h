#ifndef TORSHEAR_FEM_MEMBRANE_MEMBRANE_OUTPUT_H
#define TORSHEAR_FEM_MEMBRANE_MEMBRANE_OUTPUT_H

#include "fem/membrane/explicit_membrane.h"

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>

#include <string>
#include <utility>
#include <vector>

namespace torshear::fem
{
  /**
   * @brief VTU snapshots of the membrane with a PVD index, for ParaView
   * beside the particle snapshots: the displacement (a vector field, for
   * "Warp By Vector") and per cell the hoop, axial and shear membrane forces
   * per unit length [N/m].
   */
  class MembraneOutput
  {
  public:
    /** @brief For the membrane meshed as `triangulation`; files go to
     * `directory` as membrane_NNNNN.vtu and membrane.pvd. */
    MembraneOutput(const dealii::Triangulation<2, 3> &triangulation,
                   std::string directory);

    /** @brief Writes one snapshot at `time` [s] and rewrites the index;
     * returns the VTU file's path. */
    std::string write(const ExplicitMembrane &membrane, double time);
    /** @brief The same as snapshot number `index` (membrane_<index>.vtu,
     * beside the particles' snapshot_<index>.h5): entries from `index` on
     * are replaced; after a restart (an output made anew with index > 0)
     * the earlier entries are taken over from the directory's
     * membrane.pvd. */
    std::string write(const ExplicitMembrane &membrane, double time,
                      unsigned int index);

  private:
    /** The entries of an earlier run's membrane.pvd before `index`. */
    void take_over(unsigned int index);

    dealii::Triangulation<2, 3> triangulation_;
    dealii::FESystem<2, 3> fe_;
    dealii::DoFHandler<2, 3> dof_handler_;
    std::vector<std::array<unsigned int, 3>> dof_of_vertex_;
    std::string directory_;
    std::vector<std::pair<double, std::string>> records_;
  };
} // namespace torshear::fem

#endif
