#include "coupling/gap_run.h"

#include "coupling/lab_data.h"
#include "coupling/process_pool.h"
#include "dem/errors.h"
#include "dem/specimen_builder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

namespace torshear::coupling
{
  namespace
  {
    namespace fs = std::filesystem;

    std::vector<TargetCurve> lab_targets(const std::vector<LabRecord> &records,
                                         const LabTestChoice &choice,
                                         const std::string &entry)
    {
      LabSelection s;
      s.test_id = choice.id;
      s.frequency_hz = choice.frequency_hz;
      const auto picked = select(records, s);
      if (picked.empty())
        throw InputError("'gap diagnosis/" + entry + "': no lab record of " +
                         choice.label() + ".");
      std::vector<TargetCurve> out;
      for (const auto &curve : split_curves(picked))
        {
          TargetCurve t;
          t.label = curve.front().test_id;
          if (!std::isnan(curve.front().frequency_hz))
            {
              std::ostringstream f;
              f << " at " << curve.front().frequency_hz << " Hz";
              t.label += f.str();
            }
          for (const auto &r : curve)
            {
              t.gamma_percent.push_back(r.gamma_percent);
              t.modulus.push_back(1e6 * r.modulus_mpa);
              t.damping_percent.push_back(r.damping_percent);
            }
          out.push_back(t);
        }
      return out;
    }

    // the baseline and the grid over the range: DEM-level effects at
    // n + 1 values over the range, n = grid_points (the baseline is an end
    // of most ranges: n new runs); measurement effects at 21 values (exact)
    std::vector<double> effect_values(const EffectSpec &e)
    {
      std::vector<double> v{e.baseline};
      const unsigned int n =
        e.level == EffectLevel::dem ? std::max(1u, e.grid_points) : 20u;
      for (unsigned int k = 0; k <= n; ++k)
        v.push_back(e.low + (e.high - e.low) * k / n);
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end(),
                          [](double a, double b) {
                            return std::abs(a - b) <= 1e-12 * (1 + std::abs(a));
                          }),
              v.end());
      return v;
    }
    // "200kPa": the name of a twin confinement's runs
    std::string confinement_tag(const double kpa)
    {
      std::ostringstream t;
      t << kpa << "kPa";
      return t.str();
    }

    // "100 kPa": a confinement in a message
    std::string kpa_text(const double kpa)
    {
      std::ostringstream t;
      t << kpa << " kPa";
      return t.str();
    }

    std::string confinement_runs(const GapParameters &gp, const double kpa)
    {
      return gp.output_directory + "/screening_" + confinement_tag(kpa) + "_runs";
    }

    // the screening case at another confining pressure: its own specimen,
    // built and confined there (its baseline), its runs beside it
    TorsionCase confined_at(const TorsionCase &screening, const GapParameters &gp,
                            const double kpa)
    {
      TorsionCase c = screening;
      c.specimen.confining_pressure = 1e3 * kpa;
      c.test.specimen_from.clear();
      c.base.output_directory = confinement_runs(gp, kpa) + "/baseline";
      c.parameters_text += "\n# gap diagnosis: the screening case confined at " +
                           confinement_tag(kpa) + "\n";
      return c;
    }

    // every DEM run the diagnosis will need before its first fit (the
    // baselines if missing, the screening responses, the twins' truths, the
    // other packings) made at the same time by child processes of one
    // thread each, into the cache; the sequential code below then
    // finds them done (a failed child's run is retried there, in-process).
    // The screening responses twist the screening baseline's confined
    // specimen, so they start after it ('after'); the full baseline and
    // the other packings need nothing and start at once.
    // returns how many runs were made side by side
    unsigned int prefetch_runs(const GapParameters &gp,
                       const std::vector<EffectSpec> &catalogue,
                       const GapModelRunner &scr, const GapModelRunner &ful,
                       const std::vector<std::pair<std::string, const GapModelRunner *>> &others,
                       const GapChildCommand &child, std::ostream &log)
    {
      struct Request
      {
        std::string model, effect;
        double value;
        std::string directory;
        double weight; // relative cost: the longest first
        std::string after; // the model whose baseline it twists ("": none)
      };
      std::vector<Request> req;
      if (!ful.has_run({}))
        req.push_back({"full", "none", 0.0, ful.directory({}), 1e9, ""});
      // the screening model at its own confinement, then at the twins' others
      std::vector<std::pair<std::string, const GapModelRunner *>> models{
        {"screening", &scr}};
      models.insert(models.end(), others.begin(), others.end());
      for (const auto &[name, m] : models)
        if (!m->has_run({}))
          req.push_back({name, "none", 0.0, m->directory({}), 1e8, ""});
      const auto add = [&](const std::string &name, const GapModelRunner &m,
                           const EffectSpec &e, const double v) {
        const EffectSettings s{{e.name, v}};
        if (e.level != EffectLevel::dem || m.has_run(s))
          return;
        for (const auto &r : req)
          if (r.directory == m.directory(s))
            return;
        // scheduling only: a larger period factor simulates longer
        const double w = e.name == "loading rate" ? v / e.baseline : 1.0;
        req.push_back({name, e.name, v, m.directory(s), w, name});
      };
      for (const auto &[name, m] : models)
        {
          if (m != &scr && !gp.twins)
            continue;
          for (const auto &e : catalogue)
            for (const double v : effect_values(e))
              if (v != e.baseline)
                add(name, *m, e, v);
          if (gp.twins)
            for (const auto &e : catalogue)
              add(name, *m, e,
                  planted_value(e, gp.twin_planted_fraction,
                                planted_from(gp.twin_planted_from)));
        }
      for (std::size_t k = 1; k < gp.screening_seeds.size(); ++k)
        {
          const unsigned int seed = gp.screening_seeds[k];
          const std::string dir = scr.seed_directory(seed);
          if (seed != scr.case_seed() && !fs::exists(dir + "/twist.h5"))
            req.push_back({"screening", "seed", double(seed), dir, 3.0, ""});
        }
      if (req.empty())
        return 0;
      std::stable_sort(req.begin(), req.end(),
                       [](const Request &a, const Request &b) {
                         return a.weight > b.weight;
                       });
      // each model's baseline job (-1: finished before)
      const auto baseline_job = [&req](const std::string &model) {
        for (std::size_t k = 0; k < req.size(); ++k)
          if (req[k].model == model && req[k].effect == "none")
            return static_cast<int>(k);
        return -1;
      };
      std::vector<ChildJob> jobs;
      for (const auto &r : req)
        {
          fs::create_directories(r.directory);
          std::ostringstream label;
          label << r.model << " " << r.effect;
          if (r.effect != "none")
            label << " = " << r.value;
          jobs.push_back({label.str(), child(r.model, r.effect, r.value),
                          r.directory + "/process.log",
                          r.after.empty() ? -1 : baseline_job(r.after)});
        }
      log << "[gap] " << jobs.size() << " DEM runs, " << gp.parallel_runs
          << " side by side of one thread each ('parallel runs')" << std::endl;
      const auto status = run_process_pool(jobs, gp.parallel_runs, {}, log);
      for (std::size_t k = 0; k < status.size(); ++k)
        if (status[k] != 0)
          log << "[gap] " << jobs[k].label << " failed in its process; it is "
              << "retried here (its log: " << jobs[k].log_file << ")"
              << std::endl;
      return static_cast<unsigned int>(jobs.size());
    }
  } // namespace

  void run_one_gap_run(const GapParameters &gp, const TorsionCase &screening,
                       const TorsionCase &full, const std::string &model,
                       const std::string &effect, const double value,
                       std::ostream &log)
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
          {
          }
        if (!(kpa >= 1.0 && kpa <= 1.0e5))
          throw InputError("--one-run: model '" + model + "': the confining "
                           "pressure must be a number of kPa in [1, 1e5].");
      }
    // one thread: side by side, two-thread runs would share two cores and
    // spin in each other's barriers (measured 3x slower each). The numbers
    // do not depend on the thread count ('force partitions'), so a child's
    // run is bitwise the run the case's threads would make.
    TorsionCase c = confined ? confined_at(screening, gp, kpa) :
                    model == "screening" ? screening : full;
    c.base.n_threads = 1;
    GapModelRunner r(c, confined ? confinement_runs(gp, kpa) :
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

  GapResults run_gap_diagnosis(const GapParameters &gp,
                               const TorsionCase &screening,
                               const TorsionCase &full,
                               const std::map<std::string, TorsionCase> &heldout_cases,
                               std::ostream &log, const GapChildCommand &child)
  {
    const auto t_start = std::chrono::steady_clock::now();
    GapResults R;
    R.parameters = gp;
    R.bands.edges = gp.band_edges;
    if (gp.band_edges.size() != 2)
      {
        R.bands.names.clear();
        for (std::size_t k = 0; k <= gp.band_edges.size(); ++k)
          R.bands.names.push_back("band " + std::to_string(k + 1));
      }
    if (screening.test.amplitudes_percent != full.test.amplitudes_percent)
      throw InputError("'torsional test/amplitudes' of the screening case (" +
                       screening.file + ") and of the full case (" + full.file +
                       ") must be equal: the screening model's changes are "
                       "carried amplitude by amplitude.");
    const auto records =
      load_lab_tests((fs::path(gp.input_directory) / gp.lab_data).string());
    for (const auto &c : gp.fit_tests)
      for (auto &t : lab_targets(records, c, "fit tests"))
        R.fit_targets.push_back(t);
    for (const auto &c : gp.heldout_tests)
      for (auto &t : lab_targets(records, c, "held-out tests"))
        R.heldout_targets.push_back(t);
    for (const auto &id : gp.noise_tests)
      for (auto &t : lab_targets(records, {id, NAN}, "noise tests"))
        R.noise_targets.push_back(t);

    const std::string out = gp.output_directory;
    GapModelRunner scr(screening, out + "/screening_runs", "screening", log,
                       gp.effect_settle_time, gp.unsteadiness_limit);
    GapModelRunner ful(full, out + "/full_runs", "full", log,
                       gp.effect_settle_time, gp.unsteadiness_limit);
    // the twins' other confinements: the screening case confined there
    std::vector<std::unique_ptr<GapModelRunner>> confined;
    std::vector<std::pair<std::string, const GapModelRunner *>> confined_models;
    for (const double kpa : gp.twin_confinements_kpa)
      {
        if (std::abs(1e3 * kpa - screening.specimen.confining_pressure) <=
            1e-9 * screening.specimen.confining_pressure)
          throw InputError("'gap diagnosis/twin confinements': " +
                           kpa_text(kpa) + " is the screening case's "
                           "own confining pressure (" + screening.file +
                           "); allowed: other pressures in [1, 1e5] kPa, "
                           "each once.");
        for (const auto &m : confined)
          if (m->label() == "screening " + confinement_tag(kpa))
            throw InputError("'gap diagnosis/twin confinements': " +
                             kpa_text(kpa) + " is given twice; allowed: "
                             "other pressures in [1, 1e5] kPa than the "
                             "screening case's own, each once.");
        std::ostringstream name;
        name << "screening@" << kpa;
        confined.push_back(std::make_unique<GapModelRunner>(
          confined_at(screening, gp, kpa), confinement_runs(gp, kpa),
          "screening " + confinement_tag(kpa), log, gp.effect_settle_time,
          gp.unsteadiness_limit));
        confined.back()->require_specimen_at_rest(
          "'gap diagnosis/twin confinements' = " + kpa_text(kpa),
          "leave it out, or give the screening case's preparation longer "
          "('specimen/phase 3/confinement/max time').");
        confined_models.push_back({name.str(), confined.back().get()});
      }
    for (const auto &name : gp.candidates)
      {
        EffectSpec e = find_effect(scr.catalogue(), name);
        const auto &r = gp.ranges.at(name);
        if (r.high > r.low)
          {
            e.low = r.low;
            e.high = r.high;
          }
        if (r.grid_points > 0 && e.level == EffectLevel::dem)
          e.grid_points = r.grid_points;
        if (!(e.baseline >= e.low && e.baseline <= e.high))
          throw InputError("'gap diagnosis/" + name + "/range' = " +
                           std::to_string(e.low) + ", " + std::to_string(e.high) +
                           " must hold the baseline value " +
                           std::to_string(e.baseline) + ".");
        R.catalogue.push_back(e);
      }

    fs::create_directories(out); // every input is checked by now
    // 1. baselines, packings, noise
    log << "[gap] baselines: screening " << screening.file << ", full "
        << full.file << std::endl;
    if (gp.parallel_runs > 1 && child)
      {
        const auto t_pool = std::chrono::steady_clock::now();
        R.runs_side_by_side =
          prefetch_runs(gp, R.catalogue, scr, ful, confined_models, child, log);
        R.seconds_side_by_side =
          std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                        t_pool)
            .count();
      }
    R.screening_baseline = scr.curve({});
    R.full_baseline = ful.curve({});
    R.n_soil_screening = scr.baseline_twist().n_soil;
    R.n_soil_full = ful.baseline_twist().n_soil;
    R.full_twist_directory = ful.baseline_twist().twist_directory;
    // the first seed is the screening case's own packing
    for (std::size_t k = 0; k < gp.screening_seeds.size(); ++k)
      R.seed_curves.push_back(k == 0 ? R.screening_baseline :
                                       scr.seed_curve(gp.screening_seeds[k]));
    // the DEM's scatter: cycle to cycle within the baseline run (within-
    // specimen repeatability) and between packings when there are several
    {
      auto full_dem = ful.cycle_curves(), screening_dem = scr.cycle_curves();
      if (R.seed_curves.size() > 1)
        for (const auto &c : R.seed_curves)
          {
            full_dem.push_back(c);
            screening_dem.push_back(c);
          }
      R.noise = gap_noise_floor(R.noise_targets, full_dem, R.bands);
      R.twin_noise = gap_noise_floor(R.noise_targets, screening_dem, R.bands);
    }

    // 2. the screening model's responses; the full model's
    unsigned int n_dem = 0, n_done = 0;
    for (const auto &e : R.catalogue)
      if (e.level == EffectLevel::dem)
        for (const double v : effect_values(e))
          if (v != e.baseline)
            {
              ++n_dem;
              n_done += scr.has_run({{e.name, v}});
            }
    log << "[gap] screening responses: " << n_dem << " DEM runs (" << n_done
        << " done before)" << std::endl;
    unsigned int k_run = n_done;
    R.screening.model = "screening";
    R.screening.baseline = R.screening_baseline;
    R.full.model = "full";
    R.full.baseline = R.full_baseline;
    for (const auto &e : R.catalogue)
      {
        EffectResponse rs{e, {}, {}}, rf{e, {}, {}};
        for (const double v : effect_values(e))
          {
            const bool fresh = e.level == EffectLevel::dem && v != e.baseline &&
                               !scr.has_run({{e.name, v}});
            const auto c = scr.curve({{e.name, v}});
            rs.values.push_back(v);
            rs.curves.push_back(c);
            rf.values.push_back(v);
            rf.curves.push_back(e.level == EffectLevel::dem ?
                                  transfer(R.full_baseline, c, R.screening_baseline) :
                                  ful.curve({{e.name, v}}));
            if (fresh)
              {
                ++k_run;
                const double per = scr.seconds() / std::max(1u, scr.n_runs());
                log << "[gap] screening run " << k_run << " of " << n_dem
                    << " done; ETA of the responses "
                    << static_cast<long>(per * (n_dem - k_run)) << " s"
                    << std::endl;
              }
          }
        R.full_source[e.name] =
          e.level == EffectLevel::dem ?
            "full baseline + change of the screening model" :
            "full specimen's series through the measurement chain (exact)";
        R.screening.effects.push_back(rs);
        R.full.effects.push_back(rf);
      }

    // 2b. the twins' data at their other confinements: every candidate's
    // responses there; compliance keeps this confinement's spring
    if (gp.twins)
      for (auto &m : confined)
        {
          m->set_reference_modulus(scr.reference_modulus());
          ResponseLibrary L;
          L.model = m->label();
          log << "[gap] " << L.model << ": the baseline and every candidate's "
              << "responses (a twin confinement)" << std::endl;
          L.baseline = m->curve({});
          for (const auto &e : R.catalogue)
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
          const EmulationError err = emulation_error(L, R.bands);
          log << "[gap] " << L.model << ": emulation error, leave-one-out over "
              << err.left_out.size() << " runs: ln G0 " << err.log_g0
              << ", ln(G/G0)";
          for (const double x : err.shape)
            log << ' ' << x;
          log << ", D";
          for (const double x : err.damping)
            log << ' ' << x;
          log << " pp" << std::endl;
          R.twin_conditions.push_back(L);
          R.twin_condition_errors.push_back(err);
        }

    // 3. the diagnosis of the fit tests on the full model; by level, an
    // emulated (DEM-level) fit also misses by the screening library's own
    // error, which the leave-one-out check measures
    R.emulation = emulation_error(R.screening, R.bands);
    R.fit_by_level = gp.fit_noise == "by level" && !R.emulation.left_out.empty();
    R.noise_emulated = R.fit_by_level ? emulated_noise_floor(R.noise, R.emulation) :
                                        R.noise;
    R.diagnosis = diagnose(R.full, gp.candidates, R.fit_targets,
                           FitNoise{R.noise_emulated, R.noise, R.fit_by_level},
                           R.noise, R.bands);
    log << "[gap] fit tests: chi2 " << R.diagnosis.before.chi2 << " on "
        << R.diagnosis.before.n << " residuals; first of the ranking: "
        << R.diagnosis.found() << std::endl;
    const ModelCurve attributed = emulate(R.full, R.diagnosis.attributed);

    // 4. the top effects on the full specimen
    if (gp.confirm_top > 0 && !R.diagnosis.greedy.empty())
      {
        for (std::size_t k = 0; k < R.diagnosis.greedy.size() && k < gp.confirm_top; ++k)
          R.confirmed_settings[R.diagnosis.greedy[k].effect] =
            R.diagnosis.greedy[k].value;
        log << "[gap] confirming on the full specimen" << std::endl;
        R.confirmed_curve = ful.curve(R.confirmed_settings);
        R.fit_confirmed = total_gap(R.confirmed_curve, R.fit_targets, R.noise, R.bands);
        R.has_confirmed = true;
      }

    // 5. held-out tests
    for (const auto &t : R.heldout_targets)
      {
        HeldoutResult h;
        h.test = t.label;
        const std::string id = t.label.substr(0, t.label.find(' '));
        const auto other = heldout_cases.find(id);
        if (other == heldout_cases.end())
          {
            h.evaluated = true;
            h.model = "full";
            h.before = gap_between(R.full_baseline, t, R.noise, R.bands);
            h.after = gap_between(attributed, t, R.noise, R.bands);
            if (R.has_confirmed)
              {
                h.confirmed = gap_between(R.confirmed_curve, t, R.noise, R.bands);
                h.has_confirmed = true;
              }
          }
        else
          {
            GapModelRunner o(other->second, out + "/heldout_runs", id, log);
            if (!o.has_run({}))
              h.note = "its full-specimen case " + other->second.file +
                       " has not been run (torshear run " + other->second.file +
                       ")";
            else
              {
                h.evaluated = true;
                h.model = "full specimen of " + other->second.file +
                          " + the attributed changes of the G1 models";
                const auto b = o.curve({});
                h.before = gap_between(b, t, R.noise, R.bands);
                h.after = gap_between(transfer(b, attributed, R.full_baseline), t,
                                      R.noise, R.bands);
                // the G1 confirmation run's change (run, not emulated),
                // carried onto this case's own baseline
                if (R.has_confirmed)
                  {
                    h.confirmed =
                      gap_between(transfer(b, R.confirmed_curve, R.full_baseline), t,
                                  R.noise, R.bands);
                    h.has_confirmed = true;
                    h.model += "; confirmed: the change of the G1 confirmation run";
                  }
              }
          }
        R.heldout.push_back(h);
      }

    // 6. twins on the screening model; their floor: the lab's spread and
    // what parts a truth run from its emulation ('twin model noise')
    R.twin_floor_from_emulation = gp.twin_model_noise == "emulation error" &&
                                  !R.emulation.left_out.empty();
    if (R.twin_floor_from_emulation)
      R.twin_noise = twin_noise_floor(R.noise, R.emulation);
    R.twin_drawn = gp.twin_drawn_noise == "lab spread" ? lab_spread(R.twin_noise) :
                                                         R.twin_noise;
    log << "[gap] emulation error, leave-one-out over " << R.emulation.left_out.size()
        << " screening runs: ln G0 " << R.emulation.log_g0 << ", ln(G/G0)";
    for (const double x : R.emulation.shape)
      log << ' ' << x;
    log << ", D";
    for (const double d : R.emulation.damping)
      log << ' ' << d;
    log << " pp; the twins' floor: lab and "
        << (R.twin_floor_from_emulation ? "emulation error" :
                                          "model scatter (cycles, packings)")
        << (gp.twin_model_noise == "emulation error" &&
                !R.twin_floor_from_emulation ?
              " (no DEM response has values on both sides of another)" :
              "")
        << "; drawn on the truths: "
        << (gp.twin_drawn_noise == "lab spread" ? "the lab's spread" :
                                                  "the twins' floor")
        << std::endl;
    if (gp.twins)
      {
        const auto &amps = screening.test.amplitudes_percent;
        R.twin_heldout.assign(amps.size(), false);
        for (const double a : gp.twin_heldout_amplitudes)
          {
            bool found = false;
            for (std::size_t i = 0; i < amps.size(); ++i)
              if (std::abs(amps[i] - a) <= 1e-6 * a)
                found = R.twin_heldout[i] = true;
            if (!found)
              throw InputError("'gap diagnosis/twin held-out amplitudes': " +
                               std::to_string(a) +
                               " % is not an amplitude of the screening case.");
          }
        for (const auto &e : R.catalogue)
          {
            TwinCase tc;
            tc.planted = e.name;
            tc.value = planted_value(e, gp.twin_planted_fraction,
                                     planted_from(gp.twin_planted_from));
            log << "[gap] twin: " << e.name << " planted" << std::endl;
            tc.truth = scr.curve({{e.name, tc.value}});
            for (auto &m : confined)
              tc.other_truths.push_back(m->curve({{e.name, tc.value}}));
            R.twin_cases.push_back(tc);
          }
        TwinCase null;
        null.truth = R.screening_baseline;
        for (const auto &L : R.twin_conditions)
          null.other_truths.push_back(L.baseline);
        R.twin_cases.push_back(null);
        // the fitting data's conditions: this confinement, then the others
        std::vector<const ResponseLibrary *> libraries{&R.screening};
        for (const auto &L : R.twin_conditions)
          libraries.push_back(&L);
        // each fit's floor: exact fits (measurement-level effects on the
        // truth's own baseline run) miss the truth by the drawn noise alone
        const FitNoise fit_noise{R.twin_noise, R.twin_drawn,
                                 gp.twin_fit_noise == "by level"};
        // each other confinement's floors: its own emulation error ('twin
        // confinement floor = own') or the first's
        const bool own = gp.twin_confinement_floor == "own" &&
                         R.twin_floor_from_emulation;
        std::vector<FitNoise> condition_floors;
        for (std::size_t k = 0; k < R.twin_conditions.size(); ++k)
          {
            const bool measured = !R.twin_condition_errors[k].left_out.empty();
            R.twin_condition_noise.push_back(
              own && measured ? twin_noise_floor(R.noise, R.twin_condition_errors[k]) :
                                R.twin_noise);
            if (own && !measured)
              log << "[gap] " << R.twin_conditions[k].model << ": no emulation "
                  << "error measured; its fits divide by the first confinement's "
                  << "floor" << std::endl;
          }
        for (const auto &n : R.twin_condition_noise)
          condition_floors.push_back({n, R.twin_drawn, fit_noise.by_level});
        std::vector<const FitNoise *> floors;
        if (!R.twin_conditions.empty())
          {
            floors.push_back(&fit_noise);
            for (const auto &n : condition_floors)
              floors.push_back(&n);
          }
        // what the fitting amplitudes can tell, before any noise is drawn
        for (const auto &tc : R.twin_cases)
          {
            R.identifiability.push_back(
              identifiability(libraries, gp.candidates, tc, fit_noise,
                              R.twin_drawn, R.bands, R.twin_heldout, floors));
            const auto &id = R.identifiability.back();
            log << "[gap] identifiability: " << tc.planted << " detected with p "
                << id.p_detect;
            if (!id.rivals.empty())
              log << ", nearest rival " << id.nearest().effect << " (delta chi2 "
                  << id.nearest().delta << ")";
            log << std::endl;
          }
        // every planted case under several noise draws: the confusion
        // matrix counts draws, so one lucky or unlucky draw does not decide
        for (unsigned int r = 0; r < gp.twin_noise_draws; ++r)
          for (std::size_t k = 0; k < R.twin_cases.size(); ++k)
            {
              const unsigned int seed =
                gp.twin_noise_seed + 1000u * r + static_cast<unsigned int>(k);
              R.twins.push_back(run_twin(libraries, gp.candidates,
                                         R.twin_cases[k], fit_noise,
                                         R.twin_drawn, R.bands,
                                         R.twin_heldout, seed, floors));
              R.twins.back().noise_seed = seed;
            }
        R.confusion = confusion_matrix(gp.candidates, R.twins);
        log << "[gap] twins: planted effect first in " << R.confusion.n_correct
            << " of " << R.confusion.n_twins << "; null twin reports a gap "
            << "in " << R.confusion.n_null_gap << " of " << R.confusion.n_null
            << " draws" << std::endl;
      }
    std::vector<const GapModelRunner *> runners{&scr, &ful};
    for (const auto &m : confined)
      runners.push_back(m.get());
    for (const auto *m : runners)
      for (auto q : m->quality())
        {
          q.run = m->label() + " " + q.run;
          R.quality.push_back(q);
        }
    R.seconds_screening = scr.seconds();
    R.seconds_full = ful.seconds();
    R.runs_screening = scr.n_runs();
    for (const auto &m : confined)
      {
        R.seconds_screening += m->seconds();
        R.runs_screening += m->n_runs();
      }
    R.runs_full = ful.n_runs();
    R.seconds_total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start)
        .count();
    return R;
  }

} // namespace torshear::coupling
