#ifndef TORSHEAR_DEM_CONTACT_MODELS_DAMPING_NONE_H
#define TORSHEAR_DEM_CONTACT_MODELS_DAMPING_NONE_H

namespace torshear::dem
{
  /** @brief No dashpot. */
  struct NoDamping
  {
    static constexpr const char *name = "none";
    static constexpr const char *reference = "-";
    struct Params
    {
      double beta;
    };
    static double coefficient(const Params &, const double,
                              const double) noexcept
    {
      return 0.0;
    }
  };
} // namespace torshear::dem

#endif
