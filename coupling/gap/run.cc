#include "coupling/gap/run.h"

#include "common/errors.h"
#include "coupling/analysis/lab_data.h"
#include "coupling/gap/run_stages.h"
#include "coupling/gap/run_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

namespace torshear::gap
{
  using namespace internal;

  namespace
  {
    namespace fs = std::filesystem;
  } // namespace

  void run_one_gap_run(const GapParameters &gp,
                       const coupling::TorsionCase &screening,
                       const coupling::TorsionCase &full,
                       const std::string &model, const std::string &effect,
                       const double value, std::ostream &log)
  {
    // "screening@200": the screening case confined at 200 kPa (a twin
    // confinement)
    const std::string at = "screening@";
    const bool confined = model.rfind(at, 0) == 0;
    if (model != "screening" && model != "full" && !confined)
      throw InputError("--one-run: model '" + model +
                       "' must be 'screening', 'full' or 'screening@KPA'.");
    double kpa = 0.0;
    if (confined)
      {
        try
          {
            kpa = std::stod(model.substr(at.size()));
          }
        catch (const std::exception &)
          {}
        if (!(kpa >= 1.0 && kpa <= 1.0e5))
          throw InputError("--one-run: model '" + model +
                           "': the confining "
                           "pressure must be a number of kPa in [1, 1e5].");
      }
    // one thread: side by side, two-thread runs would share two cores and
    // spin in each other's barriers (measured 3x slower each). The numbers
    // do not depend on the thread count ('force partitions'), so a child's
    // run is bitwise the run the case's threads would make.
    coupling::TorsionCase c = confined ? confined_at(screening, gp, kpa) :
                              model == "screening" ? screening :
                                                     full;
    c.base.n_threads = 1;
    GapModelRunner r(c,
                     confined ? confinement_runs(gp, kpa) :
                                gp.output_directory + "/" + model + "_runs",
                     model, log, gp.effect_settle_time, gp.unsteadiness_limit);
    if (confined)
      r.require_specimen_at_rest("'gap diagnosis/twin confinements' = " +
                                   kpa_text(kpa),
                                 "its runs are not made.");
    if (effect == "none")
      r.curve({});
    else if (effect == "seed")
      {
        if (!(value >= 1.0 && value == std::floor(value)))
          throw InputError("--one-run: seed " + std::to_string(value) +
                           " must be a positive integer.");
        r.seed_curve(static_cast<unsigned int>(value));
      }
    else
      {
        find_effect(r.catalogue(), effect); // InputError if unknown
        r.curve({{effect, value}});
      }
  }

  GapResults run_gap_diagnosis(
    const GapParameters &gp, const coupling::TorsionCase &screening,
    const coupling::TorsionCase &full,
    const std::map<std::string, coupling::TorsionCase> &heldout_cases,
    std::ostream &log, const GapChildCommand &child)
  {
    const auto t_start = std::chrono::steady_clock::now();
    GapResults results;
    results.parameters = gp;
    set_up(gp, screening, full, results);
    GapModels models = make_models(gp, screening, full, log);
    build_catalogue(gp, *models.screening, results);
    fs::create_directories(
      gp.output_directory); // every input is checked by now
    // 1. baselines, packings, noise
    log << "[gap] baselines: screening " << screening.file << ", full "
        << full.file << std::endl;
    run_baselines(gp, models, child, log, results);
    // 2. the screening model's responses; the full model's; the twins'
    // data at their other confinements
    run_responses(models, log, results);
    if (gp.twins)
      run_twin_conditions(models, log, results);
    // 3. the diagnosis of the fit tests on the full model
    const ModelCurve attributed = fit_real_data(gp, log, results);
    // 4. the top effects on the full specimen
    confirm_on_full(gp, *models.full, log, results);
    // 5. held-out tests
    evaluate_heldout(gp, heldout_cases, attributed, log, results);
    // 6. twins on the screening model
    set_twin_floors(gp, log, results);
    if (gp.twins)
      run_twins(gp, screening, models, log, results);
    collect_costs(models, results);
    results.seconds_total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start)
        .count();
    return results;
  }
} // namespace torshear::gap
