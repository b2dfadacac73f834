#ifndef TORSHEAR_COUPLING_EXCHANGE_CLOSEST_POINT_H
#define TORSHEAR_COUPLING_EXCHANGE_CLOSEST_POINT_H

namespace torshear::coupling
{
  /** @brief The point of a bilinear quadrilateral closest to a given one. */
  struct SurfacePoint
  {
    double xi, eta;   ///< reference coordinates in [0, 1]^2
    double point[3];  ///< on the surface [m]
    double normal[3]; ///< unit normal dx/dxi x dx/deta there [-]
    double distance;  ///< |given - point| [m]
  };

  /**
   * @brief Closest point of the bilinear patch x(xi, eta) through the four
   * vertices v (deal.II's lexicographic order: (0,0), (1,0), (0,1), (1,1))
   * to c: Newton's method on |x - c|^2 over [0, 1]^2, each step projected
   * onto the square (docs/theory/membrane.md, "Contact").
   */
  SurfacePoint closest_point_on_quad(const double (&v)[4][3],
                                     const double (&c)[3]);
} // namespace torshear::coupling

#endif
