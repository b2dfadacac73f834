#include "dem/specimen/torsion_test.h"

#include "common/errors.h"
#include "dem/dem_solver.h"
#include "dem/series_file.h"
#include "dem/specimen/boundary_torques.h"
#include "dem/specimen/measurement.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace torshear::dem
{
  std::vector<TwistSegment>
  twist_schedule(const TorsionTestParameters &t, const double height,
                 const double radius, const double bulk_density,
                 const double mean_diameter, const double pressure)
  {
    std::vector<TwistSegment> out;
    double t0 = t.settle_time;
    for (const double a : t.amplitudes_percent)
      {
        TwistSegment s;
        s.amplitude_percent = a;
        // eq. (1): gamma at r = 0.8 R from the top twist
        s.theta0 = 1e-2 * a * height / (t.representative_radius * radius);
        const double g = t.g0_estimate / (1.0 + a / t.reference_strain_percent);
        s.transit_time = height / std::sqrt(g / bulk_density);
        if (t.loading == LoadingRule::quasi_static)
          s.period = t.period_factor * s.transit_time;
        else // the study's theta0 sin(0.5 pi t / t0), t0 = theta0 / (2 pi f)
          s.period = 4.0 * s.theta0 / (2.0 * M_PI * t.study_frequency);
        // eq. (2): peak strain rate 2 pi gamma_a / T, grains of 2500 kg/m^3
        s.inertial_number = 2.0 * M_PI * 1e-2 * a / s.period * mean_diameter /
                            std::sqrt(pressure / 2500.0);
        // whole periods: the drive runs on without a jump into the first
        // analysed cycle
        s.drive_start = t0;
        s.t_start = t0 + (out.empty() ? t.conditioning_cycles : 0u) * s.period;
        t0 = s.t_start + t.cycles * s.period;
        out.push_back(s);
      }
    return out;
  }

  std::vector<std::array<double, 3>>
  motion_schedule(const std::vector<TwistSegment> &s)
  {
    std::vector<std::array<double, 3>> m;
    for (const auto &k : s)
      m.push_back({{k.drive_start, k.theta0, 1.0 / k.period}});
    return m;
  }

  namespace
  {
    /** The comment of strip_twist*.csv (without "# " and the cut). */
    std::string strips_comment(const TorsionTestParameters &t,
                               const double height)
    {
      std::ostringstream o;
      o << "twist (least-squares rigid rotation) of the soil spheres (r > "
           "0.2 R) of each of "
        << t.profile_strips << " horizontal strips over H = " << height
        << " m, from the start of the test [rad]; strip j spans "
           "[j, j + 1] H / n ("
        << (t.strip_membership == StripMembership::start ?
              "the grains whose centre was in it at the start" :
              "the grains in it now")
        << ")";
      return o.str();
    }

    /** "time,twist_0,...\n" */
    std::string strips_columns(const unsigned int n_strips)
    {
      std::ostringstream o;
      o << "time";
      for (unsigned int j = 0; j < n_strips; ++j)
        o << ",twist_" << j;
      o << "\n";
      return o.str();
    }

    /** The comment and columns of plane_torque.csv. */
    std::string torque_header(const std::size_t n_radii)
    {
      std::ostringstream o;
      o << "# cumulative torque T(r) through z = H/2 (soil-soil "
           "contacts, contact point inside r) [N m]; r_k = k R / 20\n"
           "time";
      for (unsigned int j = 0; j < n_radii; ++j)
        o << ",T_" << j + 1;
      o << "\n";
      return o.str();
    }

    const char *const series_header =
      "# time [s],segment [-],theta top [rad],gamma at r [-],torque on the "
      "soil from the cap's rigid body [N m],torque on the soil from the base "
      "band [N m],tau = r T / J_p [Pa],vertical load on the cap [N],cap "
      "height change [m],then the means over the interval before the row: "
      "time [s],theta [rad],gamma [-],torque from the cap band [N m],from the "
      "base band [N m],tau [Pa],samples [-],torque the cap passes to a "
      "coupled membrane through its seal and contacts at the row [N m] (0 "
      "for the tethered membrane, whose share is in the base band's "
      "torque)\n"
      "time,segment,theta,gamma,torque_top,torque_base,tau,cap_force,cap_z,"
      "time_mean,theta_mean,gamma_mean,torque_top_mean,torque_base_mean,"
      "tau_mean,samples,torque_membrane\n";
  } // namespace

  TwistRecorder::TwistRecorder(
    const std::string &directory, const std::vector<TwistSegment> &segments,
    const TorsionTestParameters &t, const double height, const double radius,
    const ParticleArrays &start, const double resume_time,
    const unsigned int soil_type, const double start_time)
    : directory_(directory)
    , segments_(segments)
    , t_(t)
    , height_(height)
    , radius_(radius)
    , soil_type_(soil_type)
  {
    std::filesystem::create_directories(directory);
    positions_by_id(start, x_start_, y_start_, z_start_);
    // the strips of the twist profile and the radii of the cumulative
    // torque, recorded with every row (the analysis takes their
    // amplitude at the drive frequency: coupling/torsion/profile_lockin.h)
    for (unsigned int j = 1; j <= 20; ++j)
      torque_radii_.push_back(radius * j / 20.0);
    open_files(resume_time);
    next_record_ =
      resume_time > 0.0 ?
        start_time +
          (std::floor((resume_time - start_time) / t.record_interval + 1e-9) +
           1) *
            t.record_interval :
        start_time;
    next_average_ =
      next_record_ - t.record_interval * (1.0 - 1.0 / t.torque_samples);
    // (after a resume the first row's mean covers only the rest of its
    // interval: the samples column says how many it has)
  }

  void TwistRecorder::open_files(const double resume_time)
  {
    const bool resume = resume_time > 0.0;
    open_series(series_, directory_ + "/series.csv", series_header, resume,
                resume_time);
    const std::string comment = "# " + strips_comment(t_, height_);
    const std::string columns = strips_columns(t_.profile_strips);
    std::ostringstream cut;
    if (t_.strip_outlier_cut > 0.0)
      cut << "; grains further than " << t_.strip_outlier_cut
          << " x 1.4826 MAD from the strip's median angle left out "
             "(every grain: strip_twist_all.csv)";
    open_series(strips_, directory_ + "/strip_twist.csv",
                comment + cut.str() + "\n" + columns, resume, resume_time);
    if (t_.strip_outlier_cut > 0.0)
      {
        open_series(strips_all_, directory_ + "/strip_twist_all.csv",
                    comment + "; every grain, none left out as an outlier\n" +
                      columns,
                    resume, resume_time);
        strips_all_.precision(10);
      }
    open_series(plane_torque_, directory_ + "/plane_torque.csv",
                torque_header(torque_radii_.size()), resume, resume_time);
    series_.precision(12);
    strips_.precision(10);
    plane_torque_.precision(10);
  }

  void TwistRecorder::observe(const DemSolver &solver)
  {
    // the means: torque_samples evenly spaced samples, the last at the row
    const double step = t_.record_interval / t_.torque_samples;
    if (solver.time() >= next_average_ * (1.0 - 1e-12))
      {
        accumulate(solver);
        next_average_ = next_record_ - t_.record_interval + (n_sum_ + 1) * step;
      }
    if (solver.time() >= next_record_ * (1.0 - 1e-12))
      {
        sample(solver);
        next_record_ += t_.record_interval;
        next_average_ = next_record_ - t_.record_interval + step;
      }
  }

  std::vector<double> TwistRecorder::state() const
  {
    return {next_record_, next_average_, sum_time_,     sum_theta_,
            sum_top_,     sum_base_,     double(n_sum_)};
  }

  void TwistRecorder::set_state(const std::vector<double> &v)
  {
    if (v.empty())
      return;
    if (v.size() != 7 || !(v[6] >= 0.0 && v[6] <= t_.torque_samples))
      throw InputError("the twist recorder's state in the checkpoint has " +
                       std::to_string(v.size()) +
                       " entries (7 expected) or a sample count outside [0, "
                       "'torque samples']: a damaged checkpoint.");
    next_record_ = v[0];
    next_average_ = v[1];
    sum_time_ = v[2];
    sum_theta_ = v[3];
    sum_top_ = v[4];
    sum_base_ = v[5];
    n_sum_ = static_cast<unsigned int>(v[6]);
  }

  std::array<double, 2>
  TwistRecorder::band_torques(const DemSolver &solver) const
  {
    // the torque the cap's rigid body (glued band, cap spheres, membrane
    // rings sealed to it) passes to the free soil, and the base band's:
    // the study's band torque plus the few direct cap-soil contacts
    // (membrane-soil contacts of the tethered membrane are left out)
    const auto type = static_cast<std::uint16_t>(soil_type_);
    const auto t = band_torques_z(solver, {{1, 2}}, type);
    return {{-t[0], -t[1]}};
  }

  double TwistRecorder::membrane_torque(const DemSolver &solver) const
  {
    double t = 0.0; // the cap's particles are tagged 1 (band_torques)
    for (const auto &b : solver.coupled_bodies())
      t -= b->torque_on_group(1);
    return t;
  }

  void TwistRecorder::accumulate(const DemSolver &solver)
  {
    const auto t = band_torques(solver);
    sum_time_ += solver.time();
    sum_theta_ += solver.motion_groups()[0].measured_angle(solver.time());
    sum_top_ += t[0];
    sum_base_ += t[1];
    ++n_sum_;
  }

  void TwistRecorder::sample(const DemSolver &solver)
  {
    const auto &g = solver.motion_groups();
    const auto t = band_torques(solver);
    const double theta = g[0].measured_angle(solver.time());
    const double r = t_.representative_radius * radius_;
    const double jp = M_PI * std::pow(radius_, 4) / 2.0;
    unsigned int seg = 0;
    for (unsigned int k = 0; k < segments_.size(); ++k)
      if (segments_[k].t_start <= solver.time())
        seg = k;
    const double n = std::max(1u, n_sum_);
    const double theta_mean = n_sum_ ? sum_theta_ / n : theta;
    const double top_mean = n_sum_ ? sum_top_ / n : t[0];
    series_ << solver.time() << ',' << seg << ',' << theta << ','
            << theta * r / height_ << ',' << t[0] << ',' << t[1] << ','
            << r * t[0] / jp << ',' << -g[0].body_force + g[0].applied_force
            << ',' << g[0].z_offset << ','
            << (n_sum_ ? sum_time_ / n : solver.time()) << ',' << theta_mean
            << ',' << theta_mean * r / height_ << ',' << top_mean << ','
            << (n_sum_ ? sum_base_ / n : t[1]) << ',' << r * top_mean / jp
            << ',' << n_sum_ << ',' << membrane_torque(solver) << '\n';
    series_.flush();
    profiles(solver);
    sum_time_ = sum_theta_ = sum_top_ = sum_base_ = 0.0;
    n_sum_ = 0;
  }

  void TwistRecorder::profiles(const DemSolver &solver)
  {
    // the soil, bands included
    const auto tw =
      strip_twist(solver.particles(), x_start_, y_start_, 0.0, height_,
                  t_.profile_strips, 0.2 * radius_,
                  static_cast<int>(soil_type_),
                  t_.strip_membership == StripMembership::start ? z_start_ :
                                                                  no_z_,
                  t_.strip_outlier_cut);
    strips_ << solver.time();
    for (const double v : tw.twist)
      strips_ << ',' << v;
    strips_ << '\n';
    strips_.flush();
    if (strips_all_.is_open())
      {
        strips_all_ << solver.time();
        for (const double v : tw.twist_all)
          strips_all_ << ',' << v;
        strips_all_ << '\n';
        strips_all_.flush();
      }
    const auto tr = plane_torque_z(solver, 0.5 * height_, torque_radii_,
                                   static_cast<std::uint16_t>(soil_type_));
    plane_torque_ << solver.time();
    for (const double v : tr)
      plane_torque_ << ',' << v;
    plane_torque_ << '\n';
    plane_torque_.flush();
  }
} // namespace torshear::dem
