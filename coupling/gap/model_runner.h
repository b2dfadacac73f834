#ifndef TORSHEAR_COUPLING_GAP_MODEL_RUNNER_H
#define TORSHEAR_COUPLING_GAP_MODEL_RUNNER_H

#include "coupling/gap/effects.h"
#include "coupling/gap/metric.h"
#include "coupling/torsion/torsion_case.h"
#include "coupling/torsion/torsion_results.h"
#include "coupling/torsion/torsion_run.h"
#include "dem/specimen/parameters.h"

#include <chrono>
#include <limits>
#include <map>
#include <ostream>
#include <string>

namespace torshear::gap
{
  /** @brief The quality gate's reading of one amplitude of one run. */
  struct RunQuality
  {
    std::string run; ///< the run's key ("baseline", "seed 2", ...)
    double amplitude_percent = 0.0;
    double unsteadiness =
      0.0;                ///< coupling::AmplitudeResult::torque_unsteadiness
    bool dropped = false; ///< left out of the response library
  };

  /**
   * @brief The curves of one case with effects switched on: the DEM-level
   * part of the settings is a twist of the case's confined specimen with
   * the changed law or loading (run once into <runs>/<key>/ and reused by
   * later calls and later invocations; the baseline is the case's own
   * output), the measurement part is applied to that run's series.
   */
  class GapModelRunner
  {
  public:
    /** @param effect_settle_time at rest before a DEM-effect twist (at
     * least the case's own settle time) [s]
     * @param unsteadiness_limit an amplitude of an effect run whose torque
     * unsteadiness exceeds it is dropped from curve() (G and D NaN: the
     * packing rearranged, the point is not the effect's response) [-] */
    GapModelRunner(
      const coupling::TorsionCase &c, const std::string &runs_directory,
      const std::string &label, std::ostream &log,
      double effect_settle_time = 0.0,
      double unsteadiness_limit = std::numeric_limits<double>::infinity());

    /** @brief G, D per amplitude with `settings` (runs if needed). */
    ModelCurve curve(const EffectSettings &settings);

    /**
     * @brief The baseline cycle by cycle (one curve per cycle): the
     * within-run repeatability of the model.
     */
    std::vector<ModelCurve> cycle_curves();

    /** @brief Another packing: the case with insertion seed `seed`. */
    ModelCurve seed_curve(unsigned int seed);

    const std::vector<EffectSpec> &catalogue() const { return catalogue_; }
    const std::string &label() const { return label_; }
    /** @brief The baseline's small-strain G (fixes the compliance spring),
     * or the one set by set_reference_modulus. */
    double reference_modulus();
    /**
     * @brief Fixes G_ref of the compliance ratio to another model's (the
     * same apparatus at another confinement: the same spring k_b) [Pa].
     */
    void set_reference_modulus(double modulus) { reference_modulus_ = modulus; }
    /**
     * @brief The baseline's specimen, built by this runner, must be at rest
     * at the end of its preparation: the baseline and every run twisting
     * it stop with InputError otherwise (`what`: the case, `advice`: how
     * to go on, both in the message).
     */
    void require_specimen_at_rest(const std::string &what,
                                  const std::string &advice)
    {
      rest_what_ = what;
      rest_advice_ = advice;
    }
    const coupling::CyclicTwist &baseline_twist();
    /** @brief Seconds spent stepping in this object, runs made. */
    double seconds() const { return seconds_; }
    unsigned int n_runs() const { return n_runs_; }
    /** @brief The gate's reading of every amplitude of every run read. */
    const std::vector<RunQuality> &quality() const { return quality_; }
    /** @brief Whether the DEM part of `settings` has been run. */
    bool has_run(const EffectSettings &settings) const;
    /** @brief Where the DEM part of `settings` is run. */
    std::string directory(const EffectSettings &settings) const;
    /** @brief Where the packing of insertion seed `seed` is run. */
    std::string seed_directory(unsigned int seed) const;
    /** @brief The case's own insertion seed (its baseline's packing). */
    unsigned int case_seed() const { return case_.base.insertion.seed; }

  private:
    struct Run
    {
      coupling::CyclicTwist twist;
      coupling::TwistSeries series;
    };
    const Run &run(const EffectSettings &settings);
    const Run &run_case(const std::string &key, const coupling::TorsionCase &c);

    coupling::TorsionCase case_;
    std::string runs_directory_, label_;
    std::ostream &log_;
    double effect_settle_time_ = 0.0, unsteadiness_limit_;
    std::vector<RunQuality> quality_;
    /// records the run's amplitudes once; true where the gate drops them
    std::vector<bool>
    gate(const std::string &key,
         const std::vector<coupling::AmplitudeResult> &results);
    std::vector<EffectSpec> catalogue_;
    std::map<std::string, Run> runs_;
    double seconds_ = 0.0;
    unsigned int n_runs_ = 0;
    double reference_modulus_ = 0.0;      ///< > 0: set_reference_modulus
    std::string rest_what_, rest_advice_; ///< require_specimen_at_rest
    void check_specimen_at_rest() const;
  };
} // namespace torshear::gap

#endif
