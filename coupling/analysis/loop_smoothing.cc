#include "coupling/analysis/loop_smoothing.h"

#include "common/errors.h"

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace torshear::coupling
{
  LoopSeries periodic_fit(const LoopSeries &s, const double t0,
                          const double period, const unsigned int harmonics,
                          const unsigned int m)
  {
    const double t1 = t0 + period, tol = 1e-9 * period;
    std::vector<std::size_t> in;
    for (std::size_t k = 0; k < s.time.size(); ++k)
      if (s.time[k] >= t0 - tol && s.time[k] <= t1 + tol)
        in.push_back(k);
    const unsigned int n_par = 2 * harmonics + 2;
    if (in.size() < n_par + 1)
      throw InputError(s.source + ": the cycle from t = " + std::to_string(t0) +
                       " s holds " + std::to_string(in.size()) +
                       " samples; a fit of " + std::to_string(harmonics) +
                       " harmonics needs at least " +
                       std::to_string(n_par + 1) + ".");
    const double w = 2.0 * M_PI / period, t_mid = t0 + 0.5 * period;
    auto row = [&](const double t, Eigen::RowVectorXd &r) {
      r(0) = 1.0;
      r(1) = (t - t_mid) / period;
      for (unsigned int k = 1; k <= harmonics; ++k)
        {
          r(2 * k) = std::sin(k * w * (t - t0));
          r(2 * k + 1) = std::cos(k * w * (t - t0));
        }
    };
    Eigen::MatrixXd a(in.size(), n_par);
    Eigen::MatrixXd y(in.size(), 2);
    Eigen::RowVectorXd r(n_par);
    for (std::size_t j = 0; j < in.size(); ++j)
      {
        row(s.time[in[j]], r);
        a.row(j) = r;
        y(j, 0) = s.gamma[in[j]];
        y(j, 1) = s.tau[in[j]];
      }
    const Eigen::MatrixXd c = a.colPivHouseholderQr().solve(y);
    LoopSeries out;
    out.source = s.source;
    for (unsigned int j = 0; j <= m; ++j)
      {
        const double t = t0 + period * j / m;
        row(t, r);
        r(1) = 0.0; // the drift is not part of the loop
        out.time.push_back(t);
        out.gamma.push_back(r * c.col(0));
        out.tau.push_back(r * c.col(1));
      }
    return out;
  }
} // namespace torshear::coupling
