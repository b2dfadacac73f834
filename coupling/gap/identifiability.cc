#include "coupling/gap/identifiability.h"

#include <boost/math/distributions/non_central_chi_squared.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace torshear::gap
{
  double noncentral_chi2_sf(const double dof, const double lambda,
                            const double x)
  {
    if (lambda <= 0.0)
      return 1.0 - chi2_cdf(dof, x);
    if (x <= 0.0)
      return 1.0;
    return boost::math::cdf(boost::math::complement(
      boost::math::non_central_chi_squared_distribution<double>(dof, lambda),
      x));
  }

  RivalFit Identifiability::nearest() const
  {
    return rivals.empty() ? RivalFit{} : rivals.front();
  }

  namespace
  {
    // RMS of drawn / floor SD over the residuals of the used points: the
    // level once, the shape at every point but the first, D at every point
    double noise_ratio(const std::vector<const GapNoise *> &floors,
                       const GapNoise &drawn,
                       const coupling::StrainBands &bands,
                       const std::vector<TargetCurve> &truths)
    {
      const auto sq = [](const double a, const double b) {
        return b > 0.0 ? (a / b) * (a / b) : 1.0;
      };
      double ss = 0.0;
      unsigned int m = 0;
      for (std::size_t k = 0; k < truths.size(); ++k)
        {
          const TargetCurve &truth = truths[k];
          const GapNoise &noise = *floors[k];
          ss += sq(drawn.sd_log_g0, noise.sd_log_g0);
          ++m;
          for (std::size_t i = 0; i < truth.gamma_percent.size(); ++i)
            {
              if (!truth.use[i])
                continue;
              const unsigned int b = bands.band_of(truth.gamma_percent[i]);
              if (i > 0)
                {
                  ss += sq(drawn.sd_shape[b], noise.sd_shape[b]);
                  ++m;
                }
              ss += sq(drawn.sd_damping[b], noise.sd_damping[b]);
              ++m;
            }
        }
      return std::sqrt(ss / m);
    }

    // the drawn noise's SD of a residual (its key: target, quantity and
    // point; one truth per condition, so the target is the condition)
    double drawn_sd(const long long key, const GapNoise &drawn,
                    const coupling::StrainBands &bands,
                    const std::vector<TargetCurve> &truths)
    {
      const auto target = static_cast<std::size_t>(key / 100000000LL);
      const long long quantity = (key / 1000000LL) % 100LL;
      const auto point = static_cast<std::size_t>(key % 1000000LL);
      const auto &truth = truths.at(target);
      const unsigned int b = bands.band_of(truth.gamma_percent[point]);
      return quantity == 0 ? drawn.sd_log_g0 :
             quantity == 1 ? drawn.sd_shape[b] :
                             drawn.sd_damping[b];
    }

    // Mean and SD of score(b) - score(a) when the truth carries the drawn
    // noise eps (residual u - eps): per residual the difference is
    // c - 2 eps beta + eps^2 alpha, alpha = 1/s_b^2 - 1/s_a^2, beta = u_b/s_b^2
    // - u_a/s_a^2 (a residual one model lacks counts 0 for it), so the mean
    // is sum c + d^2 alpha (+ the log-determinants with by_level) and the
    // variance sum 4 d^2 beta^2 + 2 d^4 alpha^2
    void score_difference(const Gap &a, const Gap &b, const bool with_log_det,
                          const std::set<long long> *on, const GapNoise &drawn,
                          const coupling::StrainBands &bands,
                          const std::vector<TargetCurve> &truths, double &mean,
                          double &sd)
    {
      struct Pair
      {
        double u_a = 0.0, w_a = 0.0, u_b = 0.0, w_b = 0.0; // w = 1/s^2
      };
      std::map<long long, Pair> pairs;
      const auto counted = [on](const long long key) {
        return on == nullptr || on->count(key) > 0;
      };
      // each model's residual and weight, by key (u_a, w_a or u_b, w_b)
      const auto collect = [&](const Gap &g, double Pair::*u, double Pair::*w) {
        for (std::size_t i = 0; i < g.keys.size(); ++i)
          if (counted(g.keys[i]))
            {
              auto &p = pairs[g.keys[i]];
              p.*u = g.residuals[i];
              p.*w = 1.0 / (g.sigmas[i] * g.sigmas[i]);
            }
      };
      collect(a, &Pair::u_a, &Pair::w_a);
      collect(b, &Pair::u_b, &Pair::w_b);
      mean = 0.0;
      double var = 0.0;
      for (const auto &[key, p] : pairs)
        {
          const double d2 = std::pow(drawn_sd(key, drawn, bands, truths), 2);
          const double alpha = p.w_b - p.w_a,
                       beta = p.u_b * p.w_b - p.u_a * p.w_a;
          mean += p.u_b * p.u_b * p.w_b - p.u_a * p.u_a * p.w_a + d2 * alpha;
          // ln sigma^2 = -ln w, of a residual the model has
          if (with_log_det)
            mean += (p.w_b > 0.0 ? -std::log(p.w_b) : 0.0) -
                    (p.w_a > 0.0 ? -std::log(p.w_a) : 0.0);
          var += 4.0 * d2 * beta * beta + 2.0 * d2 * d2 * alpha * alpha;
        }
      sd = std::sqrt(var);
      // two fits that agree to rounding (an effect and its copy) differ by
      // nothing: rounding is not information
      if (sd < 1e-9 && std::abs(mean) < 1e-9)
        mean = sd = 0.0;
    }

    // P(a normal with this mean and SD is above x)
    double above(const double mean, const double sd, const double x)
    {
      if (!(sd > 0.0))
        return mean > x ? 1.0 : (mean < x ? 0.0 : 0.5);
      return 0.5 * std::erfc(-(mean - x) / sd / std::sqrt(2.0));
    }
  } // namespace

  Identifiability identifiability(const ResponseLibrary &library,
                                  const std::vector<std::string> &candidates,
                                  const TwinCase &twin, const FitNoise &noise,
                                  const GapNoise &drawn,
                                  const coupling::StrainBands &bands,
                                  const std::vector<bool> &heldout)
  {
    return identifiability(std::vector<const ResponseLibrary *>{&library},
                           candidates, twin, noise, drawn, bands, heldout);
  }

  namespace
  {
    /** The twin's noise-free truth @p t as a target, held-out points unused. */
    TargetCurve noise_free_truth(const ModelCurve &t,
                                 const std::string &planted,
                                 const std::vector<bool> &heldout)
    {
      TargetCurve truth;
      truth.label = "noise-free truth " + planted;
      truth.gamma_percent = t.gamma_percent;
      truth.modulus = t.modulus;
      truth.damping_percent = t.damping_percent;
      truth.use.resize(truth.gamma_percent.size());
      for (std::size_t i = 0; i < truth.use.size(); ++i)
        truth.use[i] = i >= heldout.size() || !heldout[i];
      return truth;
    }

    /** The scores of the planted effect's fit and its rivals: the fit's own
     *  test and each rival's chance of being beaten, rivals by delta. */
    void score_fits(Identifiability &id, const EffectFit &self,
                    const std::vector<EffectFit> &rivals, const FitNoise &noise,
                    const GapNoise &drawn, const coupling::StrainBands &bands,
                    const std::vector<TargetCurve> &truths)
    {
      // by level the ranking scores every fit on the points all of them
      // cover (score_on_common_points), and the fit's gain on the points it
      // and the baseline cover
      std::vector<const Gap *> all{&self.after};
      for (const auto &f : rivals)
        all.push_back(&f.after);
      const std::set<long long> ranked = common_keys(all);
      const std::set<long long> gained = common_keys(
        {&(noise.by_level ? self.start : self.before), &self.after});
      const std::set<long long> *on_ranked = noise.by_level ? &ranked : nullptr,
                                *on_gained = noise.by_level ? &gained : nullptr;
      const auto score = [&](const EffectFit &f) {
        return noise.by_level ? f.after.deviance_on(ranked) : f.after.chi2;
      };
      id.chi2_self = self.after.chi2;
      id.exact = self.exact;
      // the fit's own test: chi2 lowered by more than 3.84 against its
      // floor; on noisy data the gain is G - 2 eps.(m_A - m_0) (the noise's
      // own sum of squares cancels: one floor for both)
      id.fit_gain = self.delta_chi2;
      double mean, sd;
      score_difference(self.after, noise.by_level ? self.start : self.before,
                       noise.by_level, on_gained, drawn, bands, truths, mean,
                       sd);
      id.p_fit = id.fit_gain > 0.0 ? above(mean, sd, chi2_quantile_95(1)) : 0.0;
      for (const auto &f : rivals)
        {
          RivalFit r;
          r.effect = f.effect;
          r.value = f.value;
          r.chi2 = f.after.chi2;
          r.delta = score(f) - score(self);
          // a negative delta (the rival fits the truth better than the
          // planted effect's emulation) keeps its sign in the mean
          score_difference(self.after, f.after, noise.by_level, on_ranked,
                           drawn, bands, truths, mean, sd);
          r.p_beaten = above(mean, sd, 0.0);
          id.rivals.push_back(r);
        }
      std::stable_sort(id.rivals.begin(), id.rivals.end(),
                       [](const RivalFit &a, const RivalFit &b) {
                         return a.delta < b.delta;
                       });
    }
  } // namespace

  Identifiability
  identifiability(const std::vector<const ResponseLibrary *> &libraries,
                  const std::vector<std::string> &candidates,
                  const TwinCase &twin, const FitNoise &noise,
                  const GapNoise &drawn, const coupling::StrainBands &bands,
                  const std::vector<bool> &heldout,
                  const std::vector<const FitNoise *> &floors)
  {
    check_conditions("identifiability of twin", twin, libraries.size(),
                     floors.size());
    Identifiability id;
    id.planted = twin.planted;
    id.value = twin.value;
    std::vector<TargetCurve> truths;
    std::vector<FitCondition> data;
    std::vector<const GapNoise *> emulated;
    Gap before;
    for (std::size_t k = 0; k < libraries.size(); ++k)
      {
        const ModelCurve &t = k == 0 ? twin.truth : twin.other_truths[k - 1];
        const TargetCurve truth = noise_free_truth(t, twin.planted, heldout);
        // detection: the baseline's gap is tested against the drawn noise
        // (it is a computed run of the truth's packing), and every residual
        // normalised by it carries unit normal noise, so the baseline's
        // chi2 against the noisy truth is noncentral chi2 with n dof and
        // this noncentrality
        before.add(gap_between(libraries[k]->baseline, truth, drawn, bands));
        truths.push_back(truth);
        data.push_back(
          {libraries[k], {truth}, floors.empty() ? nullptr : floors[k]});
        emulated.push_back(floors.empty() ? &noise.emulated :
                                            &floors[k]->emulated);
      }
    id.n = before.n;
    id.chi2_baseline = before.chi2;
    id.threshold = chi2_quantile_95(before.n);
    id.p_detect = noncentral_chi2_sf(id.n, id.chi2_baseline, id.threshold);
    id.noise_ratio = noise_ratio(emulated, drawn, bands, truths);
    if (twin.planted == "none")
      return id;

    const EffectFit self = fit_effect(data, {}, twin.planted, noise, bands);
    std::vector<EffectFit> rivals;
    for (const auto &c : candidates)
      if (c != twin.planted)
        rivals.push_back(fit_effect(data, {}, c, noise, bands));
    score_fits(id, self, rivals, noise, drawn, bands, truths);
    return id;
  }
} // namespace torshear::gap
