#ifndef TORSHEAR_DEM_PARTICLE_GRADING_H
#define TORSHEAR_DEM_PARTICLE_GRADING_H

#include <cstdint>
#include <string>
#include <vector>

namespace torshear::dem
{
  /** @brief One size range of a grading: diameters uniform in [min, max]. */
  struct GradingRange
  {
    double diameter_min;  ///< [m]
    double diameter_max;  ///< [m]
    double mass_fraction; ///< [-]
  };

  /**
   * @brief Parses "dmin dmax fraction; dmin dmax fraction; ..." (m, m, -);
   * InputError naming `path` for malformed entries, dmin > dmax, negative
   * fractions, or fractions that do not sum to 1 (within 1e-3).
   */
  std::vector<GradingRange> parse_grading(const std::string &text,
                                          const std::string &path);

  /**
   * @brief Number fraction of each range from its mass fraction:
   * n_k ~ w_k / E[d^3]_k, E[d^3] = (b^4 - a^4) / (4 (b - a)) for diameters
   * uniform in [a, b] (docs/theory/specimen.md, eq. 1).
   */
  std::vector<double> number_fractions(const std::vector<GradingRange> &g);

  /** @brief Mean particle volume of the grading [m^3], eq. (2). */
  double mean_particle_volume(const std::vector<GradingRange> &g);

  /**
   * @brief Diameters of n particles: counts per range by largest remainder,
   * diameters uniform within each range, order shuffled; deterministic for
   * a seed.
   */
  std::vector<double> draw_diameters(const std::vector<GradingRange> &g,
                                     unsigned int n, std::uint64_t seed);

  /**
   * @brief Number of particles that give void ratio e in a volume V [m^3]:
   * N = V / ((1 + e) E[V_p]), eq. (3). InputError naming `path` if e is
   * outside [0.35, 3] (below 0.35 no random packing of spheres reaches it).
   */
  unsigned int count_for_void_ratio(const std::vector<GradingRange> &g,
                                    double void_ratio, double volume,
                                    const std::string &path);
} // namespace torshear::dem

#endif
