#include "coupling/gap/run_stages.h"

#include "common/errors.h"
#include "coupling/analysis/lab_data.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace torshear::gap::internal
{
  namespace
  {
    namespace fs = std::filesystem;

    /** InputError unless a twin confinement is new and not the case's own. */
    void check_confinement(const coupling::TorsionCase &screening,
                           const GapModels &models, const double kpa)
    {
      if (std::abs(1e3 * kpa - screening.specimen.confining_pressure) <=
          1e-9 * screening.specimen.confining_pressure)
        throw InputError("'gap diagnosis/twin confinements': " + kpa_text(kpa) +
                         " is the screening case's "
                         "own confining pressure (" +
                         screening.file +
                         "); allowed: other pressures in [1, 1e5] kPa, "
                         "each once.");
      for (const auto &m : models.confined)
        if (m->label() == "screening " + confinement_tag(kpa))
          throw InputError(
            "'gap diagnosis/twin confinements': " + kpa_text(kpa) +
            " is given twice; allowed: "
            "other pressures in [1, 1e5] kPa than the "
            "screening case's own, each once.");
    }

    /** The emulation error of one library, as the log states it. */
    void log_emulation_error(std::ostream &log, const std::string &what,
                             const EmulationError &err)
    {
      log << "[gap] " << what << ": emulation error, leave-one-out over "
          << err.left_out.size() << " runs: ln G0 " << err.log_g0
          << ", ln(G/G0)";
      for (const double x : err.shape)
        log << ' ' << x;
      log << ", D";
      for (const double x : err.damping)
        log << ' ' << x;
      log << " pp" << std::endl;
    }

    /** A held-out test on a case of its own (another grading). */
    HeldoutResult heldout_on_case(const TargetCurve &t, const std::string &id,
                                  const coupling::TorsionCase &other,
                                  const ModelCurve &attributed,
                                  const std::string &out, std::ostream &log,
                                  const GapResults &results)
    {
      HeldoutResult h;
      h.test = t.label;
      GapModelRunner o(other, out + "/heldout_runs", id, log);
      if (!o.has_run({}))
        {
          h.note = "its full-specimen case " + other.file +
                   " has not been run (torshear run " + other.file + ")";
          return h;
        }
      h.evaluated = true;
      h.model = "full specimen of " + other.file +
                " + the attributed changes of the G1 models";
      const auto b = o.curve({});
      h.before = gap_between(b, t, results.noise, results.bands);
      h.after = gap_between(transfer(b, attributed, results.full_baseline), t,
                            results.noise, results.bands);
      // the G1 confirmation run's change (run, not emulated), carried onto
      // this case's own baseline
      if (results.has_confirmed)
        {
          h.confirmed = gap_between(transfer(b, results.confirmed_curve,
                                             results.full_baseline),
                                    t, results.noise, results.bands);
          h.has_confirmed = true;
          h.model += "; confirmed: the change of the G1 confirmation run";
        }
      return h;
    }
  } // namespace

  void set_up(const GapParameters &gp, const coupling::TorsionCase &screening,
              const coupling::TorsionCase &full, GapResults &results)
  {
    results.bands.edges = gp.band_edges;
    if (gp.band_edges.size() != 2)
      {
        results.bands.names.clear();
        for (std::size_t k = 0; k <= gp.band_edges.size(); ++k)
          results.bands.names.push_back("band " + std::to_string(k + 1));
      }
    if (screening.test.amplitudes_percent != full.test.amplitudes_percent)
      throw InputError("'torsional test/amplitudes' of the screening case (" +
                       screening.file + ") and of the full case (" + full.file +
                       ") must be equal: the screening model's changes are "
                       "carried amplitude by amplitude.");
    const auto records = coupling::load_lab_tests(
      (fs::path(gp.input_directory) / gp.lab_data).string());
    for (const auto &c : gp.fit_tests)
      for (auto &t : lab_targets(records, c, "fit tests"))
        results.fit_targets.push_back(t);
    for (const auto &c : gp.heldout_tests)
      for (auto &t : lab_targets(records, c, "held-out tests"))
        results.heldout_targets.push_back(t);
    for (const auto &id : gp.noise_tests)
      for (auto &t : lab_targets(records, {id, NAN}, "noise tests"))
        results.noise_targets.push_back(t);
  }

  GapModels make_models(const GapParameters &gp,
                        const coupling::TorsionCase &screening,
                        const coupling::TorsionCase &full, std::ostream &log)
  {
    const std::string out = gp.output_directory;
    GapModels m;
    m.screening =
      std::make_unique<GapModelRunner>(screening, out + "/screening_runs",
                                       "screening", log, gp.effect_settle_time,
                                       gp.unsteadiness_limit);
    m.full = std::make_unique<GapModelRunner>(full, out + "/full_runs", "full",
                                              log, gp.effect_settle_time,
                                              gp.unsteadiness_limit);
    // the twins' other confinements: the screening case confined there
    for (const double kpa : gp.twin_confinements_kpa)
      {
        check_confinement(screening, m, kpa);
        std::ostringstream name;
        name << "screening@" << kpa;
        m.confined.push_back(std::make_unique<GapModelRunner>(
          confined_at(screening, gp, kpa), confinement_runs(gp, kpa),
          "screening " + confinement_tag(kpa), log, gp.effect_settle_time,
          gp.unsteadiness_limit));
        m.confined.back()->require_specimen_at_rest(
          "'gap diagnosis/twin confinements' = " + kpa_text(kpa),
          "leave it out, or give the screening case's preparation longer "
          "('specimen/phase 3/confinement/max time').");
        m.confined_models.push_back({name.str(), m.confined.back().get()});
      }
    return m;
  }

  void build_catalogue(const GapParameters &gp, const GapModelRunner &screening,
                       GapResults &results)
  {
    for (const auto &name : gp.candidates)
      {
        EffectSpec e = find_effect(screening.catalogue(), name);
        const auto &r = gp.ranges.at(name);
        if (r.high > r.low)
          {
            e.low = r.low;
            e.high = r.high;
          }
        if (r.grid_points > 0 && e.level == EffectLevel::dem)
          e.grid_points = r.grid_points;
        if (!(e.baseline >= e.low && e.baseline <= e.high))
          throw InputError(
            "'gap diagnosis/" + name + "/range' = " + std::to_string(e.low) +
            ", " + std::to_string(e.high) + " must hold the baseline value " +
            std::to_string(e.baseline) + ".");
        results.catalogue.push_back(e);
      }
  }

  void run_baselines(const GapParameters &gp, GapModels &models,
                     const GapChildCommand &child, std::ostream &log,
                     GapResults &results)
  {
    GapModelRunner &screening_model = *models.screening,
                   &full_model = *models.full;
    if (gp.parallel_runs > 1 && child)
      {
        const auto t_pool = std::chrono::steady_clock::now();
        results.runs_side_by_side =
          prefetch_runs(gp, results.catalogue, models, child, log);
        results.seconds_side_by_side =
          std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                        t_pool)
            .count();
      }
    results.screening_baseline = screening_model.curve({});
    results.full_baseline = full_model.curve({});
    results.n_soil_screening = screening_model.baseline_twist().n_soil;
    results.n_soil_full = full_model.baseline_twist().n_soil;
    results.full_twist_directory = full_model.baseline_twist().twist_directory;
    // the first seed is the screening case's own packing
    for (std::size_t k = 0; k < gp.screening_seeds.size(); ++k)
      results.seed_curves.push_back(
        k == 0 ? results.screening_baseline :
                 screening_model.seed_curve(gp.screening_seeds[k]));
    // the DEM's scatter: cycle to cycle within the baseline run (within-
    // specimen repeatability) and between packings when there are several
    auto full_dem = full_model.cycle_curves(),
         screening_dem = screening_model.cycle_curves();
    if (results.seed_curves.size() > 1)
      for (const auto &c : results.seed_curves)
        {
          full_dem.push_back(c);
          screening_dem.push_back(c);
        }
    results.noise =
      gap_noise_floor(results.noise_targets, full_dem, results.bands);
    results.twin_noise =
      gap_noise_floor(results.noise_targets, screening_dem, results.bands);
  }

  void run_responses(GapModels &models, std::ostream &log, GapResults &results)
  {
    GapModelRunner &screening_model = *models.screening,
                   &full_model = *models.full;
    unsigned int n_dem = 0, n_done = 0;
    for (const auto &e : results.catalogue)
      if (e.level == EffectLevel::dem)
        for (const double v : effect_values(e))
          if (v != e.baseline)
            {
              ++n_dem;
              n_done += screening_model.has_run({{e.name, v}});
            }
    log << "[gap] screening responses: " << n_dem << " DEM runs (" << n_done
        << " done before)" << std::endl;
    unsigned int k_run = n_done;
    results.screening.model = "screening";
    results.screening.baseline = results.screening_baseline;
    results.full.model = "full";
    results.full.baseline = results.full_baseline;
    for (const auto &e : results.catalogue)
      {
        EffectResponse rs{e, {}, {}}, rf{e, {}, {}};
        for (const double v : effect_values(e))
          {
            const bool fresh = e.level == EffectLevel::dem && v != e.baseline &&
                               !screening_model.has_run({{e.name, v}});
            const auto c = screening_model.curve({{e.name, v}});
            rs.values.push_back(v);
            rs.curves.push_back(c);
            rf.values.push_back(v);
            rf.curves.push_back(
              e.level == EffectLevel::dem ?
                transfer(results.full_baseline, c, results.screening_baseline) :
                full_model.curve({{e.name, v}}));
            if (fresh)
              {
                ++k_run;
                const double per = screening_model.seconds() /
                                   std::max(1u, screening_model.n_runs());
                log << "[gap] screening run " << k_run << " of " << n_dem
                    << " done; ETA of the responses "
                    << static_cast<long>(per * (n_dem - k_run)) << " s"
                    << std::endl;
              }
          }
        results.full_source[e.name] =
          e.level == EffectLevel::dem ?
            "full baseline + change of the screening model" :
            "full specimen's series through the measurement chain (exact)";
        results.screening.effects.push_back(rs);
        results.full.effects.push_back(rf);
      }
  }

  void run_twin_conditions(GapModels &models, std::ostream &log,
                           GapResults &results)
  {
    for (auto &m : models.confined)
      {
        m->set_reference_modulus(models.screening->reference_modulus());
        ResponseLibrary L;
        L.model = m->label();
        log << "[gap] " << L.model << ": the baseline and every candidate's "
            << "responses (a twin confinement)" << std::endl;
        L.baseline = m->curve({});
        for (const auto &e : results.catalogue)
          {
            EffectResponse r{e, {}, {}};
            for (const double v : effect_values(e))
              {
                r.values.push_back(v);
                r.curves.push_back(m->curve({{e.name, v}}));
              }
            L.effects.push_back(r);
          }
        // what an emulated response at this confinement misses a run by
        const EmulationError err = emulation_error(L, results.bands);
        log_emulation_error(log, L.model, err);
        results.twin_conditions.push_back(L);
        results.twin_condition_errors.push_back(err);
      }
  }

  ModelCurve fit_real_data(const GapParameters &gp, std::ostream &log,
                           GapResults &results)
  {
    results.emulation = emulation_error(results.screening, results.bands);
    results.fit_by_level =
      gp.fit_noise == FitFloor::by_level && !results.emulation.left_out.empty();
    results.noise_emulated =
      results.fit_by_level ?
        emulated_noise_floor(results.noise, results.emulation) :
        results.noise;
    results.diagnosis =
      diagnose(results.full, gp.candidates, results.fit_targets,
               FitNoise{results.noise_emulated, results.noise,
                        results.fit_by_level},
               results.noise, results.bands);
    log << "[gap] fit tests: chi2 " << results.diagnosis.before.chi2 << " on "
        << results.diagnosis.before.n
        << " residuals; first of the ranking: " << results.diagnosis.found()
        << std::endl;
    return emulate(results.full, results.diagnosis.attributed);
  }

  void confirm_on_full(const GapParameters &gp, GapModelRunner &full,
                       std::ostream &log, GapResults &results)
  {
    if (gp.confirm_top == 0 || results.diagnosis.greedy.empty())
      return;
    for (std::size_t k = 0;
         k < results.diagnosis.greedy.size() && k < gp.confirm_top; ++k)
      results.confirmed_settings[results.diagnosis.greedy[k].effect] =
        results.diagnosis.greedy[k].value;
    log << "[gap] confirming on the full specimen" << std::endl;
    results.confirmed_curve = full.curve(results.confirmed_settings);
    results.fit_confirmed =
      total_gap(results.confirmed_curve, results.fit_targets, results.noise,
                results.bands);
    results.has_confirmed = true;
  }

  void evaluate_heldout(
    const GapParameters &gp,
    const std::map<std::string, coupling::TorsionCase> &heldout_cases,
    const ModelCurve &attributed, std::ostream &log, GapResults &results)
  {
    for (const auto &t : results.heldout_targets)
      {
        const std::string id = t.label.substr(0, t.label.find(' '));
        const auto other = heldout_cases.find(id);
        if (other != heldout_cases.end())
          {
            results.heldout.push_back(
              heldout_on_case(t, id, other->second, attributed,
                              gp.output_directory, log, results));
            continue;
          }
        HeldoutResult h;
        h.test = t.label;
        h.evaluated = true;
        h.model = "full";
        h.before =
          gap_between(results.full_baseline, t, results.noise, results.bands);
        h.after = gap_between(attributed, t, results.noise, results.bands);
        if (results.has_confirmed)
          {
            h.confirmed = gap_between(results.confirmed_curve, t, results.noise,
                                      results.bands);
            h.has_confirmed = true;
          }
        results.heldout.push_back(h);
      }
  }

  void collect_costs(const GapModels &models, GapResults &results)
  {
    std::vector<const GapModelRunner *> runners{models.screening.get(),
                                                models.full.get()};
    for (const auto &m : models.confined)
      runners.push_back(m.get());
    for (const auto *m : runners)
      for (auto q : m->quality())
        {
          q.run = m->label() + " " + q.run;
          results.quality.push_back(q);
        }
    results.seconds_screening = models.screening->seconds();
    results.seconds_full = models.full->seconds();
    results.runs_screening = models.screening->n_runs();
    for (const auto &m : models.confined)
      {
        results.seconds_screening += m->seconds();
        results.runs_screening += m->n_runs();
      }
    results.runs_full = models.full->n_runs();
  }
} // namespace torshear::gap::internal
