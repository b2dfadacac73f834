#include "dem/specimen/attach_membrane.h"

#include "common/errors.h"
#include "dem/specimen/builder.h"

namespace torshear::dem
{
  void require_membrane_model(const SpecimenBuilder &builder,
                              const AttachMembrane &attach)
  {
    if (builder.specimen().membrane == MembraneKind::fe && !attach)
      throw InputError(
        "'specimen/phase 3/membrane' = fe: this command has no FE membrane "
        "model to couple (allowed here: tethered).");
  }
} // namespace torshear::dem
