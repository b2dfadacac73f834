#ifndef TORSHEAR_DEM_SPECIMEN_TORSION_TEST_H
#define TORSHEAR_DEM_SPECIMEN_TORSION_TEST_H

#include "dem/specimen/torsion_test_parameters.h"

#include <array>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace torshear::dem
{
  class DemSolver;
  class SpecimenBuilder;
  struct ParticleArrays;

  /** @brief One amplitude of the test (docs/theory/torsion_test.md). */
  struct TwistSegment
  {
    double t_start = 0.0;           ///< first analysed cycle [s]
    double drive_start = 0.0;       ///< the drive at this amplitude begins:
                                    ///< t_start minus its conditioning
                                    ///< cycles [s]
    double amplitude_percent = 0.0; ///< gamma_a at r = 0.8 R [%]
    double theta0 = 0.0;            ///< top twist amplitude [rad]
    double period = 0.0;            ///< [s]
    double transit_time = 0.0;      ///< H / sqrt(G_guess / rho) [s]
    double inertial_number = 0.0;   ///< peak gamma-rate d / sqrt(p / rho_s)
  };

  /**
   * @brief The amplitude schedule: periods from the loading rule, segments
   * back to back, each `cycles` periods long; the first one starts its
   * drive at the settle time and its analysed cycles `conditioning cycles`
   * periods later.
   * @param height specimen height H [m]; radius R [m]; bulk_density
   * rho = M_soil / (pi R^2 H) [kg/m^3]; mean_diameter [m]; pressure p [Pa]
   */
  std::vector<TwistSegment>
  twist_schedule(const TorsionTestParameters &t, double height, double radius,
                 double bulk_density, double mean_diameter, double pressure);

  /** @brief {t_k, theta_k, f_k} of a schedule for MotionGroup::schedule. */
  std::vector<std::array<double, 3>>
  motion_schedule(const std::vector<TwistSegment> &s);

  /**
   * @brief Samples the test while it runs: torque of the contacts between
   * the cap's rigid body (motion group 1) and the rest, and of the fixed
   * base band (group 2); the top twist; tau = r T / J_p and
   * gamma = theta r / H (r = representative radius x R), as instants and
   * as means over the interval before each row; with every row the mean
   * twist of each horizontal strip of soil and the cumulative torque T(r)
   * through H/2. Files in `directory`: series.csv, strip_twist.csv,
   * plane_torque.csv (appended to after a resume). The first
   * row is at start_time [s] (a fresh start; resume_time = 0), or after
   * resume_time (> 0: the rows after it are dropped and rewritten).
   */
  class TwistRecorder
  {
  public:
    TwistRecorder(const std::string &directory,
                  const std::vector<TwistSegment> &segments,
                  const TorsionTestParameters &t, double height, double radius,
                  const ParticleArrays &start, double resume_time,
                  unsigned int soil_type, double start_time = 0.0);

    /** @brief Called after every step; samples when a record is due. */
    void observe(const DemSolver &solver);

    /** @brief The running means of the current row and the next sampling
     * times, for the checkpoint (DemSolver::attach_state), so that a
     * resumed run writes the rows of an uninterrupted one. */
    std::vector<double> state() const;
    /** @brief Restores state() after a resume (empty: a checkpoint without
     * it, the row after the resume then averages fewer samples);
     * InputError if it has the wrong size. */
    void set_state(const std::vector<double> &state);

  private:
    /** Opens (or, resuming, truncates after resume_time) the series. */
    void open_files(double resume_time);
    void sample(const DemSolver &solver);
    void accumulate(const DemSolver &solver);
    /** Strip twists and the cumulative torque of the row. */
    void profiles(const DemSolver &solver);
    /** Torques on the soil from the cap band and the base band [N m]. */
    std::array<double, 2> band_torques(const DemSolver &solver) const;
    /** The torque the cap passes to the coupled bodies (the FE membrane's
     * seal and contacts) [N m]. */
    double membrane_torque(const DemSolver &solver) const;

    std::string directory_;
    std::vector<TwistSegment> segments_;
    TorsionTestParameters t_;
    double height_, radius_;
    unsigned int soil_type_;
    double next_record_ = 0.0;
    double next_average_ = 0.0;
    /// running sums over the current interval: time, theta, top and base
    /// torque, and the number of samples
    double sum_time_ = 0.0, sum_theta_ = 0.0, sum_top_ = 0.0, sum_base_ = 0.0;
    unsigned int n_sum_ = 0;
    std::vector<double> torque_radii_;
    const std::vector<double>
      no_z_; ///< empty: strips of the grains in them now
    std::vector<double> x_start_, y_start_,
      z_start_; ///< by id: positions at t = 0
    std::ofstream series_, strips_, strips_all_, plane_torque_;
  };
} // namespace torshear::dem

#endif
