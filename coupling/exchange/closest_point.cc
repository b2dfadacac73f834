// The closest point of a bilinear quadrilateral (Newton, projected).
#include "coupling/exchange/closest_point.h"

#include <algorithm>
#include <cmath>

namespace torshear::coupling
{
  namespace
  {
    void evaluate(const double (&v)[4][3], const double xi, const double eta,
                  double *x, double *dxi, double *deta, double *dxideta)
    {
      for (unsigned int d = 0; d < 3; ++d)
        {
          const double a = v[0][d], b = v[1][d], c = v[2][d], e = v[3][d];
          x[d] = (1 - xi) * (1 - eta) * a + xi * (1 - eta) * b +
                 (1 - xi) * eta * c + xi * eta * e;
          dxi[d] = (1 - eta) * (b - a) + eta * (e - c);
          deta[d] = (1 - xi) * (c - a) + xi * (e - b);
          dxideta[d] = a - b - c + e;
        }
    }

    double dot(const double *a, const double *b)
    {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }
  } // namespace

  SurfacePoint closest_point_on_quad(const double (&v)[4][3],
                                     const double (&c)[3])
  {
    double xi = 0.5, eta = 0.5, x[3], tx[3], te[3], txe[3], r[3];
    for (unsigned int k = 0; k < 30; ++k)
      {
        evaluate(v, xi, eta, x, tx, te, txe);
        for (unsigned int d = 0; d < 3; ++d)
          r[d] = x[d] - c[d];
        // gradient and Hessian of |x - c|^2 / 2 (x is linear in each of
        // xi and eta: the only second derivative is the twist txe)
        const double g0 = dot(r, tx), g1 = dot(r, te);
        const double h00 = dot(tx, tx), h11 = dot(te, te),
                     h01 = dot(tx, te) + dot(r, txe);
        const double det = h00 * h11 - h01 * h01;
        double dxi, deta;
        if (det > 1e-14 * h00 * h11)
          {
            dxi = -(h11 * g0 - h01 * g1) / det;
            deta = -(h00 * g1 - h01 * g0) / det;
          }
        else
          {
            dxi = -g0 / h00;
            deta = -g1 / h11;
          }
        const double xi1 = std::clamp(xi + dxi, 0.0, 1.0),
                     eta1 = std::clamp(eta + deta, 0.0, 1.0);
        const bool done =
          std::abs(xi1 - xi) < 1e-13 && std::abs(eta1 - eta) < 1e-13;
        xi = xi1;
        eta = eta1;
        if (done)
          break;
      }
    SurfacePoint s;
    evaluate(v, xi, eta, s.point, tx, te, txe);
    s.xi = xi;
    s.eta = eta;
    s.normal[0] = tx[1] * te[2] - tx[2] * te[1];
    s.normal[1] = tx[2] * te[0] - tx[0] * te[2];
    s.normal[2] = tx[0] * te[1] - tx[1] * te[0];
    const double nn = std::sqrt(dot(s.normal, s.normal));
    for (double &n : s.normal)
      n /= nn;
    for (unsigned int d = 0; d < 3; ++d)
      r[d] = c[d] - s.point[d];
    s.distance = std::sqrt(dot(r, r));
    return s;
  }
} // namespace torshear::coupling
