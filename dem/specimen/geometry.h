#ifndef TORSHEAR_DEM_SPECIMEN_GEOMETRY_H
#define TORSHEAR_DEM_SPECIMEN_GEOMETRY_H

#include <array>
#include <string>
#include <vector>

namespace torshear::dem
{
  /** @brief Sphere centres of a generated body [m]. */
  using Centres = std::vector<std::array<double, 3>>;

  /**
   * @brief The study's cap clump (docs/theory/specimen.md, eq. 6): n_discs
   * stacked discs of n_rings concentric rings, ring radii evenly from
   * r_outer to r_inner, spheres of diameter d spaced `spacing` along each
   * ring (floor(2 pi rho / spacing) per ring), disc k at
   * z = z_bottom + d/2 + k d.
   */
  Centres cap_clump(double r_outer, double r_inner, unsigned int n_rings,
                    unsigned int n_discs, double diameter, double spacing,
                    double z_bottom);

  /** @brief The membrane layout and its tributary area. */
  struct MembraneLayout
  {
    Centres centres;
    double tributary_area; ///< 2 pi R H / N [m^2]
  };

  /**
   * @brief The study's membrane (eq. 7): n_rings rings of n_per_ring spheres
   * on the cylinder of radius `radius` (centres), ring j at
   * z = (j + 1/2) H / n_rings, odd rings turned by half a spacing
   * (hexagonal arrangement). InputError naming `path` if neighbouring
   * spheres would overlap (ring spacing < d, or row spacing < d sqrt(3)/2).
   */
  MembraneLayout membrane(double radius, double height, unsigned int n_rings,
                          unsigned int n_per_ring, double diameter,
                          const std::string &path);

  /**
   * @brief Moves every membrane sphere (radius r) radially towards the axis
   * until it touches the first sphere of `centres_other`/`radii_other`, or
   * by at most max_inward (eq. 8): the membrane placed on the specimen
   * surface, so that it takes over from the rigid wall without impacts.
   * @return the inward displacement of each sphere [m]
   */
  std::vector<double> wrap_membrane(Centres &membrane_centres, double r,
                                    const Centres &centres_other,
                                    const std::vector<double> &radii_other,
                                    double max_inward);
} // namespace torshear::dem

#endif
