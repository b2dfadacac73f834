#include "coupling/analysis/response_quality.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace torshear::coupling
{
  double unsteadiness(const std::vector<double> &time,
                      const std::vector<double> &y, const double t0,
                      const double period, const unsigned int cycles,
                      const unsigned int harmonics)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double t1 = t0 + cycles * period, tol = 1e-9 * period;
    std::vector<std::size_t> in;
    for (std::size_t k = 0; k < time.size() && k < y.size(); ++k)
      if (time[k] >= t0 - tol && time[k] <= t1 + tol)
        in.push_back(k);
    const unsigned int n = std::max(1u, harmonics);
    const std::size_t m = 2 + 2 * n;
    if (!(period > 0.0) || in.size() < m + 1)
      return nan;
    const double w = 2.0 * M_PI / period, t_mid = 0.5 * (t0 + t1);
    Eigen::MatrixXd a(in.size(), m);
    Eigen::VectorXd b(in.size());
    for (std::size_t r = 0; r < in.size(); ++r)
      {
        const double t = time[in[r]];
        a(r, 0) = 1.0;
        a(r, 1) = (t - t_mid) / period;
        for (unsigned int k = 1; k <= n; ++k)
          {
            a(r, 2 * k) = std::sin(k * w * (t - t0));
            a(r, 2 * k + 1) = std::cos(k * w * (t - t0));
          }
        b(r) = y[in[r]];
      }
    const Eigen::VectorXd x = a.colPivHouseholderQr().solve(b);
    const double fundamental = std::hypot(x(2), x(3));
    if (!(fundamental > 0.0))
      return nan;
    const double rms = std::sqrt((a * x - b).squaredNorm() / in.size());
    return rms / fundamental;
  }
} // namespace torshear::coupling
