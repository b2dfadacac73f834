#include "coupling/gap/model_runner.h"

#include "common/errors.h"
#include "dem/specimen/builder.h"
#include "dem/specimen/stage_record.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace torshear::gap
{
  namespace fs = std::filesystem;

  GapModelRunner::GapModelRunner(const coupling::TorsionCase &c,
                                 const std::string &runs_directory,
                                 const std::string &label, std::ostream &log,
                                 const double effect_settle_time,
                                 const double unsteadiness_limit)
    : case_(c)
    , runs_directory_(runs_directory)
    , label_(label)
    , log_(log)
    , effect_settle_time_(effect_settle_time)
    , unsteadiness_limit_(unsteadiness_limit)
  {
    const dem::SpecimenBuilder builder(c.base, c.specimen);
    catalogue_ = effect_catalogue(c.base, c.test, builder.soil_type());
  }

  const GapModelRunner::Run &
  GapModelRunner::run_case(const std::string &key,
                           const coupling::TorsionCase &c)
  {
    const auto found = runs_.find(key);
    if (found != runs_.end())
      return found->second;
    const std::string dir = c.base.output_directory;
    fs::create_directories(dir);
    const bool finished = fs::exists(dir + "/twist.h5");
    std::ofstream run_log(dir + "/gap_run.log", std::ios::app);
    log_ << "[gap] " << label_ << " " << key << ": "
         << (finished ? "reusing the finished twist in " : "running into ")
         << dir << std::endl;
    const auto t0 = std::chrono::steady_clock::now();
    Run r;
    // a runner that checks the specimen's rest itself (its own message and
    // advice, exit 2) lets the build finish; any other refuses it (exit 3)
    dem::TorsionTestParameters test = c.test;
    test.accept_not_at_rest = !rest_what_.empty();
    r.twist =
      coupling::run_cyclic_twist(c.base, c.specimen, test, c.parameters_text,
                                 finished ? coupling::TorsionRunMode::analyse :
                                            coupling::TorsionRunMode::resume,
                                 run_log);
    r.series =
      coupling::read_twist_series(r.twist.twist_directory + "/series.csv");
    if (!finished)
      {
        const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
            .count();
        seconds_ += s;
        ++n_runs_;
        log_ << "[gap] " << label_ << " " << key << ": " << s << " s"
             << std::endl;
      }
    return runs_.emplace(key, std::move(r)).first->second;
  }

  void GapModelRunner::check_specimen_at_rest() const
  {
    if (rest_what_.empty())
      return;
    const dem::SpecimenEnd e = dem::specimen_end(case_.base.output_directory);
    if (!e.found || e.at_rest)
      return;
    std::ostringstream m;
    m << rest_what_ << ": the specimen built in " << case_.base.output_directory
      << " did not come to rest (its " << e.stage << " ended at t = " << e.time
      << " s with an rms speed of " << e.rms_speed
      << " m/s), so its runs would not be the soil's response; "
      << rest_advice_;
    throw InputError(m.str());
  }

  const GapModelRunner::Run &GapModelRunner::run(const EffectSettings &settings)
  {
    const std::string key = dem_key(settings, catalogue_);
    if (key == "baseline")
      {
        const Run &b = run_case(key, case_);
        check_specimen_at_rest();
        return b;
      }
    // the baseline's specimen is what this run twists
    check_specimen_at_rest();
    coupling::TorsionCase c = case_;
    const dem::SpecimenBuilder builder(c.base, c.specimen);
    apply_dem_effects(settings, builder.soil_type(), c.base, c.test);
    c.base.validate();
    c.test.settle_time = std::max(c.test.settle_time, effect_settle_time_);
    // the baseline's confined specimen, twisted with the changed law
    c.test.specimen_from = c.test.specimen_from.empty() ?
                             case_.base.output_directory :
                             c.test.specimen_from;
    c.base.output_directory = runs_directory_ + "/" + key;
    c.parameters_text += "\n# gap diagnosis run: " + key + "\n";
    return run_case(key, c);
  }

  std::string GapModelRunner::directory(const EffectSettings &settings) const
  {
    const std::string key = dem_key(settings, catalogue_);
    return key == "baseline" ? case_.base.output_directory :
                               runs_directory_ + "/" + key;
  }

  std::string GapModelRunner::seed_directory(const unsigned int seed) const
  {
    return seed == case_.base.insertion.seed ?
             case_.base.output_directory :
             runs_directory_ + "/seed_" + std::to_string(seed);
  }

  bool GapModelRunner::has_run(const EffectSettings &settings) const
  {
    return fs::exists(directory(settings) + "/twist.h5");
  }

  std::vector<bool>
  GapModelRunner::gate(const std::string &key,
                       const std::vector<coupling::AmplitudeResult> &results)
  {
    // baselines and other packings are never dropped (they are the
    // reference and the noise floor): their readings are reported
    const bool droppable = key != "baseline" && key.rfind("seed ", 0) != 0;
    std::vector<bool> drop(results.size(), false);
    bool seen = false;
    for (const auto &q : quality_)
      seen = seen || q.run == key;
    for (std::size_t i = 0; i < results.size(); ++i)
      {
        const double u = results[i].torque_unsteadiness;
        drop[i] = droppable && std::isfinite(u) && u > unsteadiness_limit_;
        if (!seen)
          {
            quality_.push_back({key, results[i].amplitude_percent, u, drop[i]});
            if (drop[i])
              log_ << "[gap] " << label_ << " " << key << ": "
                   << results[i].amplitude_percent
                   << " % dropped by the quality gate (torque unsteadiness "
                   << u << " > " << unsteadiness_limit_ << ")" << std::endl;
          }
      }
    return drop;
  }

  const coupling::CyclicTwist &GapModelRunner::baseline_twist()
  {
    return run({}).twist;
  }

  double GapModelRunner::reference_modulus()
  {
    if (reference_modulus_ > 0.0)
      return reference_modulus_;
    const auto &b = run({});
    const auto r =
      analyse_twist_series(b.series, b.twist.segments, case_.test.cycles,
                           case_.test.loop_harmonics, "baseline");
    return r.front().modulus;
  }

  ModelCurve GapModelRunner::curve(const EffectSettings &settings)
  {
    const double g_ref = reference_modulus();
    const Run &r = run(settings);
    const auto chain =
      measurement_chain_of(settings, r.twist.radius,
                           case_.test.representative_radius, g_ref);
    const auto results =
      analyse_twist_series(apply_measurement_chain(r.series, chain),
                           r.twist.segments, case_.test.cycles,
                           case_.test.loop_harmonics, r.twist.twist_directory);
    const std::string key = dem_key(settings, catalogue_);
    const auto drop = gate(key, results);
    ModelCurve c;
    c.source = label_ + " (" + key + ")";
    for (std::size_t i = 0; i < results.size(); ++i)
      {
        const auto &a = results[i];
        c.gamma_percent.push_back(a.gamma_percent);
        c.modulus.push_back(drop[i] ? NAN : a.modulus);
        c.damping_percent.push_back(drop[i] ? NAN : a.damping_percent);
        c.modulus_scatter.push_back(std::abs(a.modulus_first - a.modulus));
        c.damping_scatter.push_back(
          std::abs(a.damping_first_percent - a.damping_percent));
      }
    return c;
  }

  std::vector<ModelCurve> GapModelRunner::cycle_curves()
  {
    const auto &b = run({});
    const auto results =
      analyse_twist_series(b.series, b.twist.segments, case_.test.cycles,
                           case_.test.loop_harmonics, "baseline");
    std::vector<ModelCurve> out(case_.test.cycles);
    for (unsigned int k = 0; k < out.size(); ++k)
      {
        out[k].source = label_ + " (cycle " + std::to_string(k + 1) + ")";
        for (const auto &a : results)
          if (k < a.cycle_modulus.size())
            {
              out[k].gamma_percent.push_back(a.gamma_percent);
              out[k].modulus.push_back(a.cycle_modulus[k]);
              out[k].damping_percent.push_back(a.cycle_damping_percent[k]);
            }
      }
    return out;
  }

  ModelCurve GapModelRunner::seed_curve(const unsigned int seed)
  {
    if (seed == case_.base.insertion.seed)
      return curve({});
    coupling::TorsionCase c = case_;
    c.base.insertion.seed = seed;
    c.test.specimen_from.clear(); // its own packing
    c.base.output_directory = seed_directory(seed);
    const Run &r = run_case("seed " + std::to_string(seed), c);
    const auto results =
      analyse_twist_series(r.series, r.twist.segments, c.test.cycles,
                           c.test.loop_harmonics, r.twist.twist_directory);
    gate("seed " + std::to_string(seed), results);
    ModelCurve m;
    m.source = label_ + " (seed " + std::to_string(seed) + ")";
    for (const auto &a : results)
      {
        m.gamma_percent.push_back(a.gamma_percent);
        m.modulus.push_back(a.modulus);
        m.damping_percent.push_back(a.damping_percent);
      }
    return m;
  }
} // namespace torshear::gap
