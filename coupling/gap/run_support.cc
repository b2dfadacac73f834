#include "coupling/gap/run_support.h"

#include "common/errors.h"
#include "common/process_pool.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace torshear::gap::internal
{
  namespace
  {
    namespace fs = std::filesystem;

    struct Request
    {
      std::string model, effect;
      double value;
      std::string directory;
      double weight;     // relative cost: the longest first
      std::string after; // the model whose baseline it twists ("": none)
    };

    // the runs still missing, with their relative cost (the longest run
    // first); the screening responses twist the screening baseline's
    // confined specimen, so they start after it ('after'); the full
    // baseline and the other packings need nothing and start at once
    std::vector<Request> prefetch_requests(
      const GapParameters &gp, const std::vector<EffectSpec> &catalogue,
      const GapModelRunner &screening_model, const GapModelRunner &full_model,
      const std::vector<std::pair<std::string, const GapModelRunner *>> &others)
    {
      std::vector<Request> req;
      if (!full_model.has_run({}))
        req.push_back({"full", "none", 0.0, full_model.directory({}), 1e9, ""});
      // the screening model at its own confinement, then at the twins' others
      std::vector<std::pair<std::string, const GapModelRunner *>> models{
        {"screening", &screening_model}};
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
          if (m != &screening_model && !gp.twins)
            continue;
          for (const auto &e : catalogue)
            for (const double v : effect_values(e))
              if (v != e.baseline)
                add(name, *m, e, v);
          if (gp.twins)
            for (const auto &e : catalogue)
              add(name, *m, e,
                  planted_value(e, gp.twin_planted_fraction,
                                gp.twin_planted_from));
        }
      for (std::size_t k = 1; k < gp.screening_seeds.size(); ++k)
        {
          const unsigned int seed = gp.screening_seeds[k];
          const std::string dir = screening_model.seed_directory(seed);
          if (seed != screening_model.case_seed() &&
              !fs::exists(dir + "/twist.h5"))
            req.push_back({"screening", "seed", double(seed), dir, 3.0, ""});
        }
      return req;
    }
  } // namespace

  std::vector<TargetCurve>
  lab_targets(const std::vector<coupling::LabRecord> &records,
              const LabTestChoice &choice, const std::string &entry)
  {
    coupling::LabSelection s;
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
  std::string confinement_tag(const double kpa)
  {
    std::ostringstream t;
    t << kpa << "kPa";
    return t.str();
  }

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

  coupling::TorsionCase confined_at(const coupling::TorsionCase &screening,
                                    const GapParameters &gp, const double kpa)
  {
    coupling::TorsionCase c = screening;
    c.specimen.confining_pressure = 1e3 * kpa;
    c.test.specimen_from.clear();
    c.base.output_directory = confinement_runs(gp, kpa) + "/baseline";
    c.parameters_text += "\n# gap diagnosis: the screening case confined at " +
                         confinement_tag(kpa) + "\n";
    return c;
  }

  unsigned int prefetch_runs(const GapParameters &gp,
                             const std::vector<EffectSpec> &catalogue,
                             const GapModels &models,
                             const GapChildCommand &child, std::ostream &log)
  {
    auto req = prefetch_requests(gp, catalogue, *models.screening, *models.full,
                                 models.confined_models);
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
} // namespace torshear::gap::internal
