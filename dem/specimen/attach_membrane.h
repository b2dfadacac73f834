#ifndef TORSHEAR_DEM_SPECIMEN_ATTACH_MEMBRANE_H
#define TORSHEAR_DEM_SPECIMEN_ATTACH_MEMBRANE_H

#include <functional>

namespace torshear::dem
{
  class DemSolver;
  class SpecimenBuilder;
  struct ParticleArrays;

  /**
   * @brief Attaches the specimen's FE membrane ('specimen/phase 3/membrane'
   * = fe) to a solver of phase 3, the rest or the twist, from the state the
   * stage starts from (or the solver's loaded checkpoint). The FE model is
   * in coupling/exchange (attach_specimen_membrane), which dem/ does not
   * include: the program passes it in.
   */
  using AttachMembrane =
    std::function<void(const SpecimenBuilder &builder,
                       const ParticleArrays &start, DemSolver &solver)>;

  /** @brief InputError when the membrane is fe and `attach` is empty. */
  void require_membrane_model(const SpecimenBuilder &builder,
                              const AttachMembrane &attach);
} // namespace torshear::dem

#endif
