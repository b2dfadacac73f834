#ifndef TORSHEAR_DEM_CONTACT_MODELS_ROLLING_NONE_H
#define TORSHEAR_DEM_CONTACT_MODELS_ROLLING_NONE_H

#include "dem/contact_models/kinematics.h"

namespace torshear::dem
{
  /** @brief No rolling resistance (the default). */
  struct NoRolling
  {
    static constexpr const char *name = "none";
    static constexpr const char *reference = "-";
    struct Params
    {
      double rolling_friction;
    };
    struct History
    {
      double mx, my, mz;
    };
    static RollingResult evaluate(const Params &, const Kinematics &,
                                  const double, const double, History &,
                                  const double) noexcept
    {
      return {0.0, 0.0, 0.0, 0.0};
    }
  };
} // namespace torshear::dem

#endif
