#include "coupling/torsion/profile_lockin.h"

#include "common/csv_table.h"
#include "coupling/analysis/profile_metrics.h"

#include <Eigen/Dense>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace torshear::coupling
{
  double in_phase_amplitude(const std::vector<double> &t,
                            const std::vector<double> &y, const double t0,
                            const double period, const unsigned int cycles)
  {
    const double t1 = t0 + cycles * period, tol = 1e-9 * period;
    std::vector<std::size_t> in;
    for (std::size_t k = 0; k < t.size() && k < y.size(); ++k)
      if (t[k] >= t0 - tol && t[k] <= t1 + tol && std::isfinite(y[k]))
        in.push_back(k);
    if (in.size() < 5)
      return NAN;
    const double w = 2.0 * M_PI / period, t_mid = 0.5 * (t0 + t1);
    Eigen::MatrixXd a(in.size(), 4);
    Eigen::VectorXd b(in.size());
    for (std::size_t j = 0; j < in.size(); ++j)
      {
        const double s = t[in[j]];
        a(j, 0) = 1.0;
        a(j, 1) = (s - t_mid) / period;
        a(j, 2) = std::sin(w * (s - t0));
        a(j, 3) = std::cos(w * (s - t0));
        b(j) = y[in[j]];
      }
    const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
    return c(2);
  }

  void write_lockin_profiles(const std::string &directory,
                             const std::vector<dem::TwistSegment> &segments,
                             const unsigned int cycles, const double height,
                             const double radius,
                             const double representative_radius)
  {
    // strip columns twist_0 .. twist_{n-1} (as many as the recorder
    // wrote), torque columns T_1 .. T_20
    const std::string strip_file = directory + "/strip_twist.csv";
    std::vector<std::string> strip_names{"time"}, torque_names{"time"};
    if (std::filesystem::exists(strip_file))
      {
        const CsvTable header = CsvTable::read(strip_file);
        for (unsigned int j = 0;
             header.has_column("twist_" + std::to_string(j)); ++j)
          strip_names.push_back("twist_" + std::to_string(j));
      }
    for (unsigned int j = 1; j <= 20; ++j)
      torque_names.push_back("T_" + std::to_string(j));
    auto strips = read_columns(strip_file, strip_names);
    auto torque = read_columns(directory + "/plane_torque.csv", torque_names);
    unsigned int n = 0;
    while (n + 1 < strips.size() && !strips[n + 1].empty() &&
           std::isfinite(strips[n + 1].front()))
      ++n;
    const double r = representative_radius * radius;
    for (unsigned int k = 0; k < segments.size(); ++k)
      {
        const auto &s = segments[k];
        std::vector<double> z, tw;
        for (unsigned int j = 0; j < n; ++j)
          {
            z.push_back((j + 0.5) * height / n);
            tw.push_back(in_phase_amplitude(strips[0], strips[j + 1], s.t_start,
                                            s.period, cycles));
          }
        std::ofstream f(directory + "/profile_" + std::to_string(k) + ".csv");
        f.precision(8);
        f << "# twist and strain along the height at amplitude "
          << s.amplitude_percent
          << " %: amplitude in phase with the top twist of the strips' mean "
             "twist over the amplitude's cycles; gamma = r d twist / dz at r "
             "= "
          << representative_radius << " R (central differences)\n"
          << "# z [m],twist [rad],gamma [-]\nz,twist,gamma\n";
        for (unsigned int j = 0; j < n; ++j)
          {
            const unsigned int lo = j > 0 ? j - 1 : 0;
            const unsigned int hi = j + 1 < n ? j + 1 : n - 1;
            const double g =
              hi > lo ? r * (tw[hi] - tw[lo]) / (z[hi] - z[lo]) : NAN;
            f << z[j] << ',' << tw[j] << ',' << g << '\n';
          }
        std::ofstream c(directory + "/cumulative_torque_" + std::to_string(k) +
                        ".csv");
        c.precision(8);
        c << "# cumulative torque T(r) through z = H/2 at amplitude "
          << s.amplitude_percent
          << " %: amplitude in phase with the top twist over its cycles\n"
             "# r [m],T(r) [N m]\nr,T\n";
        for (unsigned int j = 1; j < torque.size(); ++j)
          c << radius * j / 20.0 << ','
            << in_phase_amplitude(torque[0], torque[j], s.t_start, s.period,
                                  cycles)
            << '\n';
      }
  }
} // namespace torshear::coupling
