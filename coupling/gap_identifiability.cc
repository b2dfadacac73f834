#include "coupling/gap_identifiability.h"

#include <algorithm>
#include <cmath>

namespace torshear::coupling
{
  double noncentral_chi2_sf(const double dof, const double lambda, const double x)
  {
    if (lambda <= 0.0)
      return 1.0 - chi2_cdf(dof, x);
    // Poisson weights from the mode outwards, so large lambda do not underflow
    const double mu = 0.5 * lambda;
    const long mode = static_cast<long>(std::floor(mu));
    const auto weight = [mu](const long j) {
      return std::exp(j * std::log(mu) - mu - std::lgamma(j + 1.0));
    };
    double sf = 0.0, mass = 0.0;
    for (long j = mode; j >= 0; --j)
      {
        const double w = weight(j);
        sf += w * (1.0 - chi2_cdf(dof + 2.0 * j, x));
        mass += w;
        if (w < 1e-16 && j < mode)
          break;
      }
    for (long j = mode + 1; 1.0 - mass > 1e-14 && j < mode + 100000; ++j)
      {
        const double w = weight(j);
        sf += w * (1.0 - chi2_cdf(dof + 2.0 * j, x));
        mass += w;
        if (w < 1e-16)
          break;
      }
    return std::clamp(sf, 0.0, 1.0);
  }

  RivalFit Identifiability::nearest() const
  {
    return rivals.empty() ? RivalFit{} : rivals.front();
  }

  namespace
  {
    // RMS of drawn / floor SD over the residuals of the used points: the
    // level once, the shape at every point but the first, D at every point
    double noise_ratio(const GapNoise &noise, const GapNoise &drawn,
                       const StrainBands &bands, const TargetCurve &truth)
    {
      const auto sq = [](const double a, const double b) {
        return b > 0.0 ? (a / b) * (a / b) : 1.0;
      };
      double ss = sq(drawn.sd_log_g0, noise.sd_log_g0);
      unsigned int m = 1;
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
      return std::sqrt(ss / m);
    }
  } // namespace

  Identifiability identifiability(const ResponseLibrary &library,
                                  const std::vector<std::string> &candidates,
                                  const TwinCase &twin, const GapNoise &noise,
                                  const GapNoise &drawn,
                                  const StrainBands &bands,
                                  const std::vector<bool> &heldout)
  {
    Identifiability id;
    id.planted = twin.planted;
    id.value = twin.value;
    TargetCurve truth;
    truth.label = "noise-free truth " + twin.planted;
    truth.gamma_percent = twin.truth.gamma_percent;
    truth.modulus = twin.truth.modulus;
    truth.damping_percent = twin.truth.damping_percent;
    truth.use.resize(truth.gamma_percent.size());
    for (std::size_t i = 0; i < truth.use.size(); ++i)
      truth.use[i] = i >= heldout.size() || !heldout[i];

    // detection: the baseline's gap is tested against the drawn noise (it
    // is a computed run of the truth's packing), and every residual
    // normalised by it carries unit normal noise, so the baseline's chi2
    // against the noisy truth is noncentral chi2 with n dof and this
    // noncentrality
    const Gap before = gap_between(library.baseline, truth, drawn, bands);
    id.n = before.n;
    id.chi2_baseline = before.chi2;
    id.threshold = chi2_quantile_95(before.n);
    id.p_detect = noncentral_chi2_sf(id.n, id.chi2_baseline, id.threshold);
    id.noise_ratio = noise_ratio(noise, drawn, bands, truth);
    if (twin.planted == "none")
      return id;

    const EffectFit self =
      fit_effect(library, {}, twin.planted, {truth}, noise, bands);
    id.chi2_self = self.after.chi2;
    // the fit's own test: chi2 lowered by more than 3.84 against the floor.
    // On noisy data the gain is G - 2 eps.(m_A - m_0) (the noise's own sum
    // of squares cancels), to first order normal with SD 2 k sqrt(G)
    id.fit_gain = self.delta_chi2;
    id.p_fit = id.fit_gain > 0.0 ?
                 0.5 * std::erfc(-(id.fit_gain - chi2_quantile_95(1)) /
                                 (2.0 * std::max(id.noise_ratio, 1e-12) *
                                  std::sqrt(id.fit_gain)) /
                                 std::sqrt(2.0)) :
                 0.0;
    for (const auto &c : candidates)
      {
        if (c == twin.planted)
          continue;
        const EffectFit f = fit_effect(library, {}, c, {truth}, noise, bands);
        RivalFit r;
        r.effect = c;
        r.value = f.value;
        r.chi2 = f.after.chi2;
        r.delta = r.chi2 - id.chi2_self;
        // chi2_B - chi2_A on noisy data = delta - 2 eps.(m_B - m_A), whose
        // SD is 2 sqrt(delta) to first order (times the drawn noise's ratio
        // to the floor); a negative delta (the rival fits the truth better
        // than the planted effect's emulation) keeps its sign
        const double z = std::copysign(
          0.5 * std::sqrt(std::abs(r.delta)) / std::max(id.noise_ratio, 1e-12),
          r.delta);
        r.p_beaten = 0.5 * std::erfc(-z / std::sqrt(2.0));
        id.rivals.push_back(r);
      }
    std::stable_sort(id.rivals.begin(), id.rivals.end(),
                     [](const RivalFit &a, const RivalFit &b) {
                       return a.delta < b.delta;
                     });
    return id;
  }
} // namespace torshear::coupling
