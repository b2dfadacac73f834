#ifndef TORSHEAR_DEM_SPECIMEN_REST_H
#define TORSHEAR_DEM_SPECIMEN_REST_H

#include "common/inputs_record.h"
#include "dem/specimen/attach_membrane.h"

#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace torshear::dem
{
  class DemSolver;
  class SpecimenBuilder;
  struct ParticleArrays;

  /** @brief When the rest before the test ends (docs/theory/torsion_test.md). */
  struct RestSettings
  {
    double window = 0.0;           ///< one period of the first amplitude [s]
    double drift_limit = 0.0;      ///< tolerance x its top twist theta0 [rad]
    double max_time = 0.0;         ///< longest rest [s]
    unsigned int strips = 10;      ///< strips of the twist profile [-]
    double record_interval = 2e-5; ///< rows of rest/strip_twist.csv [s]
    bool lagrangian_strips =
      true; ///< strips of the grains in them at the start
    double strip_outlier_cut = 0.0;        ///< strip_twist's outlier cut [-]
    bool membrane_tangential_drag = false; ///< as in the test
    AttachMembrane attach_membrane;        ///< the FE membrane (or empty)
  };

  /**
   * @brief Watches the specimen at rest: every window, the twist of each
   * strip of soil (r > 0.2 R) from the start of the rest and the largest
   * change of one over the window, written as a row of `csv_file`
   * (time, max_drift, limit, twist_0, ...), and the strip twists every
   * record interval in strip_twist.csv beside it (how they move within a
   * window). observe() is true once that change is at most the limit.
   * After a resume (resume_time > 0) the rows after resume_time are
   * dropped and the last window row kept is the window's start.
   */
  class RestMonitor
  {
  public:
    RestMonitor(const std::string &csv_file, const ParticleArrays &start,
                double height, double radius, unsigned int soil_type,
                const RestSettings &settings, double start_time,
                double resume_time);

    /** @brief Called after every step; true when at rest. */
    bool observe(const DemSolver &solver);

  private:
    RestSettings s_;
    double height_, radius_;
    unsigned int soil_type_;
    const std::vector<double>
      no_z_; ///< empty: strips of the grains in them now
    std::vector<double> x_start_, y_start_,
      z_start_;                    ///< by id: at the rest's start
    std::vector<double> previous_; ///< strip twists, window start
    double next_check_ = 0.0;
    double next_record_ = 0.0;
    std::ofstream csv_, strips_;
  };

  /** @brief What the rest stage did, from its rest.csv. */
  struct RestOutcome
  {
    double start_time = 0.0; ///< [s]
    double end_time = 0.0;   ///< [s]
    unsigned int windows = 0;
    double drift = 0.0; ///< largest strip drift of the last window [rad]
    double limit = 0.0; ///< [rad]
    bool at_rest = false;
  };

  /** @brief Reads rest.csv; InputError if it has no window. */
  RestOutcome read_rest_outcome(const std::string &csv_file);

  /**
   * @brief The rest stage between the confined specimen and the test: the
   * cap held still, membrane and servo as in the test, until the
   * RestMonitor says at rest or max_time has passed. Output in
   * `<output>/rest/` (series, rest.csv, checkpoint), the rested state in
   * `<output>/rest.h5`. resume: a finished rest (rest.h5) is reused and a
   * stopped one continued from its checkpoint; otherwise it starts again
   * from `specimen`. @return the rested state's file
   */
  std::string run_rest_stage(const SpecimenBuilder &builder,
                             const std::string &specimen,
                             const RestSettings &settings, bool resume,
                             const InputsRecord &record, std::ostream &log);
} // namespace torshear::dem

#endif
