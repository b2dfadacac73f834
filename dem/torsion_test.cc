#include "dem/torsion_test.h"

#include "dem/dem_solver.h"
#include "dem/errors.h"
#include "dem/specimen_measurement.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace torshear::dem
{
  std::vector<TwistSegment> twist_schedule(const TorsionTestParameters &t,
                                           const double height,
                                           const double radius,
                                           const double bulk_density,
                                           const double mean_diameter,
                                           const double pressure)
  {
    std::vector<TwistSegment> out;
    double t0 = t.settle_time;
    for (const double a : t.amplitudes_percent)
      {
        TwistSegment s;
        s.t_start = t0;
        s.amplitude_percent = a;
        // eq. (1): gamma at r = 0.8 R from the top twist
        s.theta0 = 1e-2 * a * height / (t.representative_radius * radius);
        const double g = t.g0_estimate / (1.0 + a / t.reference_strain_percent);
        s.transit_time = height / std::sqrt(g / bulk_density);
        if (t.loading == "quasi-static")
          s.period = t.period_factor * s.transit_time;
        else // the study's theta0 sin(0.5 pi t / t0), t0 = theta0 / (2 pi f)
          s.period = 4.0 * s.theta0 / (2.0 * M_PI * t.study_frequency);
        // eq. (2): peak strain rate 2 pi gamma_a / T, grains of 2500 kg/m^3
        s.inertial_number = 2.0 * M_PI * 1e-2 * a / s.period * mean_diameter /
                            std::sqrt(pressure / 2500.0);
        t0 += t.cycles * s.period;
        out.push_back(s);
      }
    return out;
  }

  std::vector<std::array<double, 3>>
  motion_schedule(const std::vector<TwistSegment> &s)
  {
    std::vector<std::array<double, 3>> m;
    for (const auto &k : s)
      m.push_back({{k.t_start, k.theta0, 1.0 / k.period}});
    return m;
  }

  TwistRecorder::TwistRecorder(const std::string &directory,
                               const std::vector<TwistSegment> &segments,
                               const TorsionTestParameters &t,
                               const double height, const double radius,
                               const ParticleArrays &start,
                               const double resume_time,
                               const unsigned int soil_type)
    : directory_(directory)
    , segments_(segments)
    , t_(t)
    , height_(height)
    , radius_(radius)
    , soil_type_(soil_type)
  {
    std::filesystem::create_directories(directory);
    std::uint64_t max_id = 0;
    for (const auto id : start.id)
      max_id = std::max(max_id, id);
    x_start_.assign(max_id + 1, 0.0);
    y_start_.assign(max_id + 1, 0.0);
    for (unsigned int i = 0; i < start.size(); ++i)
      {
        x_start_[start.id[i]] = start.x[i];
        y_start_[start.id[i]] = start.y[i];
      }
    const std::string file = directory + "/series.csv";
    const char *header =
      "# time [s],segment [-],theta top [rad],gamma at r [-],torque on the "
      "soil from the cap band [N m],torque on the soil from the base band "
      "[N m],tau = r T / J_p [Pa],vertical load on the cap [N],cap height "
      "change [m],then the means over the interval before the row: time "
      "[s],theta [rad],gamma [-],torque from the cap band [N m],from the "
      "base band [N m],tau [Pa],samples [-]\n"
      "time,segment,theta,gamma,torque_top,torque_base,tau,cap_force,cap_z,"
      "time_mean,theta_mean,gamma_mean,torque_top_mean,torque_base_mean,"
      "tau_mean,samples\n";
    if (resume_time > 0.0 && std::filesystem::exists(file))
      {
        // keep the rows up to the checkpoint, drop the ones after it
        std::ifstream in(file);
        std::ostringstream kept;
        std::string line;
        while (std::getline(in, line))
          {
            if (line.empty() || line[0] == '#' || line.rfind("time,", 0) == 0)
              {
                kept << line << '\n';
                continue;
              }
            if (std::stod(line.substr(0, line.find(','))) <=
                resume_time * (1.0 + 1e-12))
              kept << line << '\n';
          }
        in.close();
        series_.open(file);
        series_ << kept.str();
      }
    else
      {
        series_.open(file);
        series_ << header;
      }
    series_.precision(12);
    next_record_ = resume_time > 0.0 ?
                     (std::floor(resume_time / t.record_interval + 1e-9) + 1) *
                       t.record_interval :
                     0.0;
    next_average_ = next_record_ - t.record_interval * (1.0 - 1.0 / t.torque_samples);
    // (after a resume the first row's mean covers only the rest of its
    // interval: the samples column says how many it has)
    for (const auto &s : segments)
      next_profile_.push_back(s.t_start + (t.cycles - 1) * s.period +
                              0.25 * s.period);
    for (auto &p : next_profile_)
      if (p <= resume_time)
        p = 1e300; // written before the interruption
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
    for (unsigned int k = 0; k < next_profile_.size(); ++k)
      if (solver.time() >= next_profile_[k])
        {
          profile(solver, k);
          next_profile_[k] = 1e300;
        }
  }

  std::array<double, 2> TwistRecorder::band_torques(const DemSolver &solver) const
  {
    // the study's torque: contacts between band soil and the rest of the
    // soil (membrane spheres excluded: their ring contacts would add the
    // membrane's hoop forces); the soil receives minus the band's torque
    const auto type = static_cast<std::uint16_t>(soil_type_);
    return {{-solver.band_torque_z(1, type), -solver.band_torque_z(2, type)}};
  }

  void TwistRecorder::accumulate(const DemSolver &solver)
  {
    const auto t = band_torques(solver);
    sum_time_ += solver.time();
    sum_theta_ += solver.motion_groups()[0].body_angle;
    sum_top_ += t[0];
    sum_base_ += t[1];
    ++n_sum_;
  }

  void TwistRecorder::sample(const DemSolver &solver)
  {
    const auto &g = solver.motion_groups();
    const auto t = band_torques(solver);
    const double theta = g[0].body_angle;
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
            << ',' << n_sum_ << '\n';
    series_.flush();
    sum_time_ = sum_theta_ = sum_top_ = sum_base_ = 0.0;
    n_sum_ = 0;
  }

  void TwistRecorder::profile(const DemSolver &solver, const unsigned int k)
  {
    // the soil, bands included
    const auto &all = solver.particles();
    ParticleArrays p;
    for (unsigned int i = 0; i < all.size(); ++i)
      if (all.type[i] == soil_type_)
        p.add(all.id[i], all.x[i], all.y[i], all.z[i], all.radius[i], 1.0,
              all.type[i]);
    const auto t = strip_twist(p, x_start_, y_start_, 0.0, height_,
                               t_.profile_strips, 0.2 * radius_);
    const auto gamma =
      shear_strain_profile(t, t_.representative_radius * radius_);
    std::ostringstream o;
    o.precision(8);
    o << "# twist and strain along the height at the peak of the last cycle "
         "of amplitude " << segments_[k].amplitude_percent
      << " %; twist from the start of the test, strain r dtheta/dz at r = "
      << t_.representative_radius << " R\n"
      << "# z [m],twist [rad],gamma [-],particles [-]\nz,twist,gamma,n\n";
    for (std::size_t j = 0; j < t.z.size(); ++j)
      o << t.z[j] << ',' << t.twist[j] << ','
        << (j < gamma.size() ? gamma[j] : NAN) << ',' << t.n_particles[j]
        << '\n';
    std::ofstream(directory_ + "/profile_" + std::to_string(k) + ".csv")
      << o.str();
    std::vector<double> radii;
    for (int j = 1; j <= 20; ++j)
      radii.push_back(radius_ * j / 20.0);
    const auto tr = cumulative_torque(solver.contact_forces(), 0.5 * height_,
                                      radii);
    std::ostringstream c;
    c.precision(8);
    c << "# cumulative torque through z = H/2 at the peak of amplitude "
      << segments_[k].amplitude_percent << " %\n# r [m],T(r) [N m]\nr,T\n";
    for (std::size_t j = 0; j < radii.size(); ++j)
      c << radii[j] << ',' << tr[j] << '\n';
    std::ofstream(directory_ + "/cumulative_torque_" + std::to_string(k) +
                  ".csv")
      << c.str();
  }
} // namespace torshear::dem
