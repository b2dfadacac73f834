#ifndef TORSHEAR_COUPLING_EXCHANGE_SPECIMEN_MEMBRANE_H
#define TORSHEAR_COUPLING_EXCHANGE_SPECIMEN_MEMBRANE_H

#include "coupling/exchange/fe_membrane_body.h"
#include "dem/dem_solver.h"
#include "dem/specimen/attach_membrane.h"
#include "dem/specimen/builder.h"

#include <array>
#include <memory>

namespace torshear::coupling
{
  /** @brief Where the specimen's FE membrane is (its reference mesh). */
  struct SpecimenMembraneGeometry
  {
    double radius = 0.0;   ///< the mould's R [m]
    double z_bottom = 0.0; ///< the base [m]
    double height = 0.0;   ///< base to the cap's top [m]
    double seal = 0.0;     ///< nodes from here up are sealed to the cap [m]
    unsigned int n_around = 0, n_along = 0;

    /** From the state the membrane is put on: the base band's lowest
     * bottom, the cap's top and lower face, cells near square. */
    static SpecimenMembraneGeometry of(const dem::SpecimenBuilder &builder,
                                       const dem::ParticleArrays &p);
    std::vector<double> to_state() const;
    /** InputError if `state` is not a geometry's (a damaged checkpoint). */
    static SpecimenMembraneGeometry from_state(const std::vector<double> &s);
  };

  /**
   * @brief The FE membrane of the specimen ('specimen/phase 3/membrane' =
   * fe; docs/theory/membrane.md) attached to `solver`, whose motion group 0
   * is the cap's rigid body: a latex cylinder of the mould's radius from
   * the base to the cap's top, its lowest row sealed to the base, the rows
   * beside the cap sealed to the cap's rim (they follow its twist and
   * settlement; their reactions act on the cap), the cell pressure on its
   * outer face, frictionless Hertz contact with the grains.
   *
   * Its reference mesh is the one of the stage that first built it: a
   * solver loaded from a checkpoint that carries the geometry (attached
   * state "fe membrane geometry") rebuilds that mesh and takes the
   * membrane's state from it; otherwise the mesh is made from `start`.
   * nullptr when the membrane is the tethered one.
   */
  std::shared_ptr<FeMembraneBody>
  attach_specimen_membrane(const dem::SpecimenBuilder &builder,
                           const dem::ParticleArrays &start,
                           dem::DemSolver &solver);

  /** @brief attach_specimen_membrane as the specimen driver's, the rest's
   * and the twist's hook (dem::AttachMembrane). */
  dem::AttachMembrane specimen_membrane_model();
} // namespace torshear::coupling

#endif
