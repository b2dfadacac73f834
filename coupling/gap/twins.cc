#include "coupling/gap/twins.h"

#include "common/errors.h"

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>

#include <algorithm>
#include <cmath>

namespace torshear::gap
{
  double planted_value(const EffectSpec &e, const double fraction,
                       const PlantedFrom from)
  {
    double v = e.low + fraction * (e.high - e.low);
    if (from == PlantedFrom::baseline)
      {
        // a tie within rounding (0.8 in [0.6, 1]) goes to the high end
        const double to_low = std::abs(e.low - e.baseline),
                     to_high = std::abs(e.high - e.baseline);
        const double far = to_low > to_high * (1.0 + 1e-9) ? e.low : e.high;
        v = e.baseline + fraction * (far - e.baseline);
      }
    return std::clamp(v, std::min(e.low, e.high), std::max(e.low, e.high));
  }

  TargetCurve noisy_truth(const ModelCurve &truth, const GapNoise &noise,
                          const coupling::StrainBands &bands,
                          const unsigned int seed, const std::string &label)
  {
    // Boost.Random's engine and ziggurat normal: the same draws whatever the
    // compiler and standard library (std::normal_distribution's algorithm is
    // left to the implementation)
    boost::random::mt19937_64 rng(seed);
    boost::random::normal_distribution<double> normal(0.0, 1.0);
    TargetCurve t;
    t.label = label;
    // the level of the whole curve, then the shape point by point
    const double level = std::exp(noise.sd_log_g0 * normal(rng));
    for (std::size_t i = 0; i < truth.modulus.size(); ++i)
      {
        const unsigned int b = bands.band_of(truth.gamma_percent[i]);
        const double shape = i == 0 ? 0.0 : noise.sd_shape[b] * normal(rng);
        t.gamma_percent.push_back(truth.gamma_percent[i]);
        t.modulus.push_back(truth.modulus[i] * level * std::exp(shape));
        t.damping_percent.push_back(truth.damping_percent[i] +
                                    noise.sd_damping[b] * normal(rng));
      }
    return t;
  }

  void check_conditions(const std::string &what, const TwinCase &twin,
                        const std::size_t n_libraries,
                        const std::size_t n_floors)
  {
    const std::string who = what + " " + twin.planted + ": ";
    if (n_floors != 0 && n_floors != n_libraries)
      throw InputError(who + std::to_string(n_floors) + " floors for " +
                       std::to_string(n_libraries) + " conditions.");
    if (n_libraries == 0 || twin.other_truths.size() + 1 != n_libraries)
      throw InputError(who + std::to_string(twin.other_truths.size() + 1) +
                       " truths for " + std::to_string(n_libraries) +
                       " conditions.");
  }

  unsigned int condition_seed(const unsigned int seed,
                              const std::size_t condition)
  {
    // another stream per condition, far from the seeds of other draws
    // (seed + 1000 r + k)
    return seed + 7919u * 104729u * static_cast<unsigned int>(condition);
  }

  TwinOutcome run_twin(const ResponseLibrary &library,
                       const std::vector<std::string> &candidates,
                       const TwinCase &twin, const FitNoise &fit_noise,
                       const GapNoise &drawn,
                       const coupling::StrainBands &bands,
                       const std::vector<bool> &heldout,
                       const unsigned int seed)
  {
    return run_twin(std::vector<const ResponseLibrary *>{&library}, candidates,
                    twin, fit_noise, drawn, bands, heldout, seed);
  }

  TwinOutcome
  run_twin(const std::vector<const ResponseLibrary *> &libraries,
           const std::vector<std::string> &candidates, const TwinCase &twin,
           const FitNoise &fit_noise, const GapNoise &drawn,
           const coupling::StrainBands &bands, const std::vector<bool> &heldout,
           const unsigned int seed, const std::vector<const FitNoise *> &floors)
  {
    check_conditions("twin", twin, libraries.size(), floors.size());
    const auto floor = [&](const std::size_t k) -> const FitNoise & {
      return floors.empty() ? fit_noise : *floors[k];
    };
    TwinOutcome o;
    o.planted = twin.planted;
    o.planted_value = twin.value;
    std::vector<FitCondition> data;
    Gap detect, before, after;
    std::vector<TargetCurve> cleans;
    for (std::size_t k = 0; k < libraries.size(); ++k)
      {
        const ModelCurve &truth =
          k == 0 ? twin.truth : twin.other_truths[k - 1];
        const unsigned int s = condition_seed(seed, k);
        TargetCurve fit =
          noisy_truth(truth, drawn, bands, s, "twin " + twin.planted);
        fit.use.resize(fit.gamma_percent.size());
        for (std::size_t i = 0; i < fit.use.size(); ++i)
          fit.use[i] = i >= heldout.size() || !heldout[i];
        TargetCurve clean = noisy_truth(truth, drawn, bands, s, "clean");
        clean.modulus = truth.modulus;
        clean.damping_percent = truth.damping_percent;
        TargetCurve clean_fit = clean;
        clean_fit.use = fit.use;
        clean.use.resize(fit.use.size());
        for (std::size_t i = 0; i < fit.use.size(); ++i)
          clean.use[i] = !fit.use[i];
        // the baseline is a computed run of the truth's packing: only the
        // drawn noise parts it from the truth, so its gap is tested
        // against that
        detect.add(
          gap_between(libraries[k]->baseline, clean_fit, drawn, bands));
        data.push_back(
          {libraries[k], {fit}, floors.empty() ? nullptr : floors[k]});
        cleans.push_back(clean);
      }
    o.detectable = detect.significant();
    o.diagnosis = diagnose(data, candidates, fit_noise, drawn, bands);
    o.found = o.diagnosis.found();
    for (const auto &f : o.diagnosis.ranking)
      if (f.effect == o.found)
        {
          o.found_value = f.value;
          o.low = f.low;
          o.high = f.high;
        }
    for (std::size_t k = 0; k < libraries.size(); ++k)
      {
        const GapNoise &noise = floor(k).emulated;
        o.heldout_before +=
          pointwise_gap(libraries[k]->baseline, cleans[k], noise, bands).chi2;
        o.heldout_after +=
          pointwise_gap(emulate(*libraries[k], o.diagnosis.attributed),
                        cleans[k], noise, bands)
            .chi2;
      }
    o.recovered = o.heldout_before > 0.0 ?
                    1.0 - std::sqrt(o.heldout_after / o.heldout_before) :
                    0.0;
    return o;
  }

  ConfusionMatrix confusion_matrix(const std::vector<std::string> &candidates,
                                   const std::vector<TwinOutcome> &outcomes)
  {
    ConfusionMatrix m;
    m.labels = candidates;
    m.labels.push_back("none");
    const auto index = [&](const std::string &s) {
      const auto it = std::find(m.labels.begin(), m.labels.end(), s);
      return static_cast<std::size_t>(it - m.labels.begin());
    };
    m.counts.assign(m.labels.size(),
                    std::vector<unsigned int>(m.labels.size(), 0));
    for (const auto &o : outcomes)
      {
        const std::size_t r = index(o.planted), c = index(o.found);
        if (r < m.labels.size() && c < m.labels.size())
          ++m.counts[r][c];
        if (o.planted == "none")
          {
            ++m.n_null;
            m.n_null_gap += o.found != "none";
            m.null_clean = m.null_clean && o.found == "none";
          }
        else
          {
            ++m.n_twins;
            m.n_correct += o.found == o.planted;
          }
      }
    return m;
  }
} // namespace torshear::gap
