#include "coupling/gap/attribution.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace torshear::gap
{
  namespace
  {
    constexpr double chi2_one_dof_95 = 3.841458820694124;

    // the curve at `value`, linear between the computed values, amplitude
    // by amplitude over the values whose point is there (a point the
    // quality gate dropped is NaN: its neighbours bracket instead)
    ModelCurve at_value(const EffectResponse &r, const double value)
    {
      const auto &v = r.values;
      if (v.size() == 1)
        return r.curves.front();
      ModelCurve c = r.curves.front();
      for (std::size_t i = 0; i < c.modulus.size(); ++i)
        {
          std::vector<std::size_t> ok;
          for (std::size_t k = 0; k < v.size(); ++k)
            if (std::isfinite(r.curves[k].modulus[i]) &&
                std::isfinite(r.curves[k].damping_percent[i]))
              ok.push_back(k);
          if (ok.empty())
            {
              c.modulus[i] = c.damping_percent[i] = NAN;
              continue;
            }
          std::size_t j = 0;
          while (j + 2 < ok.size() && value > v[ok[j + 1]])
            ++j;
          const auto &a = r.curves[ok[j]];
          const auto &b = r.curves[ok[std::min(j + 1, ok.size() - 1)]];
          const double w =
            ok.size() == 1 ?
              0.0 :
              std::clamp((value - v[ok[j]]) / (v[ok[j + 1]] - v[ok[j]]), 0.0,
                         1.0);
          c.gamma_percent[i] = std::exp((1 - w) * std::log(a.gamma_percent[i]) +
                                        w * std::log(b.gamma_percent[i]));
          c.modulus[i] = std::exp((1 - w) * std::log(a.modulus[i]) +
                                  w * std::log(b.modulus[i]));
          c.damping_percent[i] =
            (1 - w) * a.damping_percent[i] + w * b.damping_percent[i];
        }
      return c;
    }
  } // namespace

  namespace
  {
    // what condition c's fit with `settings` divides by: its own floors,
    // or those the fit is given
    const GapNoise &floor_of(const FitCondition &c, const FitNoise &given,
                             const EffectSettings &settings)
    {
      return (c.floors != nullptr ? *c.floors : given).of(*c.library, settings);
    }

    // the gap of the settings over every condition, each under its floor
    Gap gap_over(const std::vector<FitCondition> &data,
                 const EffectSettings &settings,
                 const std::vector<const GapNoise *> &floors,
                 const coupling::StrainBands &bands)
    {
      Gap g;
      for (std::size_t k = 0; k < data.size(); ++k)
        g.add(total_gap(emulate(*data[k].library, settings), data[k].targets,
                        *floors[k], bands));
      return g;
    }

    std::vector<const GapNoise *>
    floors_of(const std::vector<FitCondition> &data, const FitNoise &given,
              const EffectSettings &settings)
    {
      std::vector<const GapNoise *> f;
      for (const auto &c : data)
        f.push_back(&floor_of(c, given, settings));
      return f;
    }
  } // namespace

  const EffectResponse &ResponseLibrary::effect(const std::string &name) const
  {
    for (const auto &e : effects)
      if (e.spec.name == name)
        return e;
    throw InputError("effect '" + name +
                     "' has no responses in the library "
                     "of the " +
                     model + " model.");
  }

  ModelCurve transfer(const ModelCurve &base, const ModelCurve &from,
                      const ModelCurve &from_baseline)
  {
    if (from.modulus.size() != base.modulus.size() ||
        from_baseline.modulus.size() != base.modulus.size())
      throw InputError("the amplitudes of the screening and the full case "
                       "differ ('torsional test/amplitudes' must be equal).");
    ModelCurve c = base;
    for (std::size_t i = 0; i < c.modulus.size(); ++i)
      {
        c.gamma_percent[i] *=
          from.gamma_percent[i] / from_baseline.gamma_percent[i];
        c.modulus[i] *= from.modulus[i] / from_baseline.modulus[i];
        c.damping_percent[i] +=
          from.damping_percent[i] - from_baseline.damping_percent[i];
      }
    return c;
  }

  ModelCurve emulate(const ResponseLibrary &library,
                     const EffectSettings &settings)
  {
    ModelCurve c = library.baseline;
    for (const auto &[name, value] : settings)
      {
        const auto &r = library.effect(name);
        c = transfer(c, at_value(r, value), library.baseline);
      }
    return c;
  }

  Gap total_gap(const ModelCurve &model,
                const std::vector<TargetCurve> &targets, const GapNoise &noise,
                const coupling::StrainBands &bands)
  {
    Gap g;
    for (const auto &t : targets)
      g.add(gap_between(model, t, noise, bands));
    return g;
  }

  Gap total_gap(const std::vector<FitCondition> &data,
                const EffectSettings &settings, const GapNoise &noise,
                const coupling::StrainBands &bands)
  {
    Gap g;
    for (const auto &c : data)
      g.add(total_gap(emulate(*c.library, settings), c.targets, noise, bands));
    return g;
  }

  double EffectFit::explained(const std::string &band) const
  {
    const double b = before.band_chi2(band);
    return b > 0.0 ? 1.0 - after.band_chi2(band) / b :
                     std::numeric_limits<double>::quiet_NaN();
  }

  bool FitNoise::is_exact(const ResponseLibrary &library,
                          const EffectSettings &settings) const
  {
    if (!by_level)
      return false;
    for (const auto &s : settings)
      if (library.effect(s.first).spec.level != EffectLevel::measurement)
        return false;
    return true;
  }

  const GapNoise &FitNoise::of(const ResponseLibrary &library,
                               const EffectSettings &settings) const
  {
    return is_exact(library, settings) ? exact : emulated;
  }

  EffectFit fit_effect(const ResponseLibrary &library,
                       const EffectSettings &fixed, const std::string &effect,
                       const std::vector<TargetCurve> &targets,
                       const GapNoise &noise,
                       const coupling::StrainBands &bands)
  {
    return fit_effect(library, fixed, effect, targets,
                      FitNoise{noise, noise, false}, bands);
  }

  EffectFit fit_effect(const ResponseLibrary &library,
                       const EffectSettings &fixed, const std::string &effect,
                       const std::vector<TargetCurve> &targets,
                       const FitNoise &fit_noise,
                       const coupling::StrainBands &bands)
  {
    return fit_effect(std::vector<FitCondition>{{&library, targets}}, fixed,
                      effect, fit_noise, bands);
  }

  EffectFit fit_effect(const std::vector<FitCondition> &data,
                       const EffectSettings &fixed, const std::string &effect,
                       const FitNoise &fit_noise,
                       const coupling::StrainBands &bands)
  {
    if (data.empty())
      throw InputError("fit_effect: no fitting data.");
    const ResponseLibrary &library = *data.front().library;
    const auto &r = library.effect(effect);
    EffectSettings with = fixed;
    with[effect] = r.spec.baseline;
    const auto noise = floors_of(data, fit_noise, with);
    EffectFit f;
    f.effect = effect;
    f.exact = fit_noise.is_exact(library, with);
    f.before = gap_over(data, fixed, noise, bands);
    const unsigned int n = 401;
    std::vector<double> x(n), chi(n);
    double best = std::numeric_limits<double>::infinity();
    for (unsigned int k = 0; k < n; ++k)
      {
        x[k] = r.spec.low + (r.spec.high - r.spec.low) * k / (n - 1.0);
        EffectSettings s = fixed;
        s[effect] = x[k];
        chi[k] = 0.0;
        for (std::size_t c = 0; c < data.size(); ++c)
          {
            const ModelCurve m = emulate(*data[c].library, s);
            for (const auto &t : data[c].targets)
              chi[k] += chi2_between(m, t, *noise[c], bands);
          }
        if (chi[k] < best)
          {
            best = chi[k];
            f.value = x[k];
          }
      }
    f.low = f.high = f.value;
    for (unsigned int k = 0; k < n; ++k)
      if (chi[k] <= best + chi2_one_dof_95)
        {
          f.low = std::min(f.low, x[k]);
          f.high = std::max(f.high, x[k]);
        }
    EffectSettings s = fixed;
    s[effect] = f.value;
    f.after = gap_over(data, s, noise, bands);
    f.delta_chi2 = f.before.chi2 - f.after.chi2;
    f.score = f.after.chi2;
    if (fit_noise.by_level)
      {
        // the gain is the likelihood ratio against the start (the fixed
        // settings under their own floor: the baseline run is exact), so
        // the test and the ranking compare floors alike; a candidate that
        // moves the strain axis may cover other target points than the
        // start: the gain counts the points both cover
        const auto start_noise = floors_of(data, fit_noise, fixed);
        f.start = start_noise == noise ?
                    f.before :
                    gap_over(data, fixed, start_noise, bands);
        const auto on = common_keys({&f.start, &f.after});
        f.delta_chi2 = f.start.deviance_on(on) - f.after.deviance_on(on);
        f.score = f.after.deviance();
      }
    f.significant = f.delta_chi2 > chi2_one_dof_95;
    return f;
  }

  void score_on_common_points(std::vector<EffectFit> &fits)
  {
    std::vector<const Gap *> gaps;
    for (const auto &f : fits)
      gaps.push_back(&f.after);
    const auto on = common_keys(gaps);
    for (auto &f : fits)
      f.score = f.after.deviance_on(on);
  }

  std::string Diagnosis::found() const
  {
    if (!gap_significant || ranking.empty() || !ranking.front().significant)
      return "none";
    return ranking.front().effect;
  }

  Diagnosis diagnose(const ResponseLibrary &library,
                     const std::vector<std::string> &candidates,
                     const std::vector<TargetCurve> &targets,
                     const GapNoise &noise, const coupling::StrainBands &bands)
  {
    return diagnose(library, candidates, targets, noise, noise, bands);
  }

  Diagnosis diagnose(const ResponseLibrary &library,
                     const std::vector<std::string> &candidates,
                     const std::vector<TargetCurve> &targets,
                     const GapNoise &noise, const GapNoise &detection,
                     const coupling::StrainBands &bands)
  {
    return diagnose(library, candidates, targets, FitNoise{noise, noise, false},
                    detection, bands);
  }

  Diagnosis diagnose(const ResponseLibrary &library,
                     const std::vector<std::string> &candidates,
                     const std::vector<TargetCurve> &targets,
                     const FitNoise &noise, const GapNoise &detection,
                     const coupling::StrainBands &bands)
  {
    return diagnose(std::vector<FitCondition>{{&library, targets}}, candidates,
                    noise, detection, bands);
  }

  Diagnosis diagnose(const std::vector<FitCondition> &data,
                     const std::vector<std::string> &candidates,
                     const FitNoise &noise, const GapNoise &detection,
                     const coupling::StrainBands &bands)
  {
    Diagnosis d;
    // the baseline is a computed run: with by_level it is exact
    {
      std::vector<const GapNoise *> floors;
      for (const auto &c : data)
        {
          const FitNoise &n = c.floors != nullptr ? *c.floors : noise;
          floors.push_back(noise.by_level ? &n.exact : &n.emulated);
        }
      d.before = gap_over(data, {}, floors, bands);
    }
    d.gap_significant = total_gap(data, {}, detection, bands).significant();
    for (const auto &c : candidates)
      d.ranking.push_back(fit_effect(data, {}, c, noise, bands));
    if (noise.by_level)
      score_on_common_points(d.ranking);
    std::stable_sort(d.ranking.begin(), d.ranking.end(),
                     [](const EffectFit &a, const EffectFit &b) {
                       return a.score < b.score;
                     });
    if (!d.gap_significant)
      return d;
    std::vector<std::string> rest = candidates;
    while (!rest.empty())
      {
        std::vector<EffectFit> trial;
        for (const auto &c : rest)
          trial.push_back(fit_effect(data, d.attributed, c, noise, bands));
        if (noise.by_level)
          score_on_common_points(trial);
        const auto best =
          std::min_element(trial.begin(), trial.end(),
                           [](const EffectFit &a, const EffectFit &b) {
                             return a.score < b.score;
                           });
        if (!best->significant)
          break;
        d.attributed[best->effect] = best->value;
        d.greedy.push_back(*best);
        rest.erase(std::find(rest.begin(), rest.end(), best->effect));
        if (!d.greedy.back().after.significant())
          break; // what is left is inside the noise
      }
    return d;
  }
} // namespace torshear::gap
