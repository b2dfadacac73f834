#ifndef TORSHEAR_DEM_CONTACT_MODELS_TANGENTIAL_NONE_H
#define TORSHEAR_DEM_CONTACT_MODELS_TANGENTIAL_NONE_H

#include "dem/contact_models/kinematics.h"

namespace torshear::dem
{
  /** @brief No tangential force (frictionless contacts). */
  struct NoTangential
  {
    static constexpr const char *name = "none";
    static constexpr const char *reference = "-";
    struct Params
    {
      double g_star;
      double friction;
    };
    struct History
    {
      double sx, sy, sz;
    };
    /** @brief Always: this policy carries no tangential force. */
    static bool frictionless(const Params &) noexcept { return true; }

    static double stiffness(const Params &, const double, const double) noexcept
    {
      return 0.0;
    }
    static TangentialResult evaluate(const Params &, const Kinematics &,
                                     const double, const double, const double,
                                     History &h, const double) noexcept
    {
      h.sx = h.sy = h.sz = 0.0;
      return {0.0, 0.0, 0.0, 0.0, 0.0};
    }
  };
} // namespace torshear::dem

#endif
