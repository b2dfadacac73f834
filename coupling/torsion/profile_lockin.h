#ifndef TORSHEAR_COUPLING_TORSION_PROFILE_LOCKIN_H
#define TORSHEAR_COUPLING_TORSION_PROFILE_LOCKIN_H

#include "dem/specimen/torsion_test.h"

#include <string>
#include <vector>

namespace torshear::coupling
{
  /**
   * @brief Amplitude of y(t) in phase with the drive sin w (t - t0),
   * w = 2 pi / period, over [t0, t0 + cycles period]: least squares of
   * c + d (t - t_mid) / period + a sin w (t - t0) + b cos w (t - t0);
   * returns a (drift, offset and the quadrature part b removed; noise off
   * the drive frequency averaged out). NaN if fewer than 5 samples.
   */
  double in_phase_amplitude(const std::vector<double> &t,
                            const std::vector<double> &y, double t0,
                            double period, unsigned int cycles);

  /**
   * @brief Profiles of each amplitude from the recorded series
   * (strip_twist.csv, plane_torque.csv of dem::TwistRecorder in
   * `directory`): the in-phase amplitude of each strip's twist and of the
   * cumulative torque T(r) through H/2 over the amplitude's cycles.
   * Writes profile_<k>.csv (z at the strip centres, twist amplitude [rad],
   * gamma = r d twist / dz [-]) and cumulative_torque_<k>.csv (r, T [N m]).
   */
  void write_lockin_profiles(const std::string &directory,
                             const std::vector<dem::TwistSegment> &segments,
                             unsigned int cycles, double height, double radius,
                             double representative_radius);
} // namespace torshear::coupling

#endif
