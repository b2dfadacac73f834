#include "coupling/gap/metric.h"

#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace torshear::gap
{
  namespace
  {
    // ln G in the place of G/G0: the pooled spread of curves in log strain
    // (curve_comparison.h) is then the spread of ln G
    coupling::DegradationCurve log_curve(const std::vector<double> &gamma,
                                         const std::vector<double> &modulus,
                                         const std::vector<double> &damping)
    {
      std::vector<std::size_t> order(gamma.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(),
                [&](auto a, auto b) { return gamma[a] < gamma[b]; });
      coupling::DegradationCurve c;
      for (const auto k : order)
        if (gamma[k] > 0.0 && modulus[k] > 0.0 && std::isfinite(damping[k]))
          {
            c.gamma_percent.push_back(gamma[k]);
            c.modulus_ratio.push_back(std::log(modulus[k]));
            c.damping_percent.push_back(damping[k]);
          }
      return c;
    }
  } // namespace

  GapNoise gap_noise_floor(const std::vector<TargetCurve> &lab,
                           const std::vector<ModelCurve> &dem,
                           const coupling::StrainBands &bands,
                           const double min_log, const double min_damping)
  {
    // shape curves ln(G/G0) in the place of G/G0 (curve_comparison.h), and
    // the SD of ln G0 between curves
    const auto spread =
      [&](const std::vector<coupling::DegradationCurve> &curves,
          double &sd_g0) {
        std::vector<double> g0;
        std::vector<coupling::DegradationCurve> shape;
        for (auto c : curves)
          {
            if (c.gamma_percent.empty())
              continue;
            g0.push_back(c.modulus_ratio.front());
            const double ref = c.modulus_ratio.front();
            for (auto &v : c.modulus_ratio)
              v -= ref;
            shape.push_back(c);
          }
        double mean = 0.0, ss = 0.0;
        for (const double v : g0)
          mean += v / g0.size();
        for (const double v : g0)
          ss += (v - mean) * (v - mean);
        sd_g0 = g0.size() > 1 ? std::sqrt(ss / (g0.size() - 1.0)) : 0.0;
        return coupling::spread_between(shape, bands);
      };
    std::vector<coupling::DegradationCurve> l, d;
    for (const auto &c : lab)
      l.push_back(log_curve(c.gamma_percent, c.modulus, c.damping_percent));
    for (const auto &c : dem)
      d.push_back(log_curve(c.gamma_percent, c.modulus, c.damping_percent));
    GapNoise n;
    const auto sl = spread(l, n.lab_log_g0), sd = spread(d, n.dem_log_g0);
    n.sd_log_g0 = std::max(min_log, std::hypot(n.lab_log_g0, n.dem_log_g0));
    for (unsigned int b = 0; b < bands.n_bands(); ++b)
      {
        n.lab_shape.push_back(sl[b].sd_modulus_ratio);
        n.lab_damping.push_back(sl[b].sd_damping);
        n.dem_shape.push_back(sd[b].sd_modulus_ratio);
        n.dem_damping.push_back(sd[b].sd_damping);
        n.sd_shape.push_back(
          std::max(min_log,
                   std::hypot(sl[b].sd_modulus_ratio, sd[b].sd_modulus_ratio)));
        n.sd_damping.push_back(
          std::max(min_damping,
                   std::hypot(sl[b].sd_damping, sd[b].sd_damping)));
      }
    return n;
  }

  double chi2_cdf(const double dof, const double x)
  {
    if (dof <= 0.0 || x <= 0.0)
      return dof <= 0.0 && x >= 0.0 ? 1.0 : 0.0;
    return boost::math::cdf(boost::math::chi_squared_distribution<double>(dof),
                            x);
  }

  double chi2_quantile_95(const unsigned int n)
  {
    if (n == 0)
      return 0.0;
    return boost::math::quantile(
      boost::math::chi_squared_distribution<double>(n), 0.95);
  }

  namespace
  {
    // residual keys: target * 1e8 + quantity * 1e6 + point
    constexpr long long key_stride_target = 100000000LL;
    constexpr long long key_stride_quantity = 1000000LL;
  } // namespace

  double Gap::chi2_on(const std::set<long long> &on) const
  {
    double s = 0.0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (on.count(keys[i]))
        s += std::pow(residuals[i] / sigmas[i], 2);
    return s;
  }

  double Gap::deviance_on(const std::set<long long> &on) const
  {
    double s = 0.0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (on.count(keys[i]))
        s += std::pow(residuals[i] / sigmas[i], 2) +
             std::log(sigmas[i] * sigmas[i]);
    return s;
  }

  std::set<long long> common_keys(const std::vector<const Gap *> &gaps)
  {
    std::set<long long> c;
    if (gaps.empty())
      return c;
    c.insert(gaps.front()->keys.begin(), gaps.front()->keys.end());
    for (std::size_t k = 1; k < gaps.size(); ++k)
      {
        const std::set<long long> o(gaps[k]->keys.begin(), gaps[k]->keys.end());
        std::set<long long> both;
        for (const auto key : c)
          if (o.count(key))
            both.insert(key);
        c.swap(both);
      }
    return c;
  }

  bool Gap::significant() const
  {
    return n > 0 && chi2 > chi2_quantile_95(n);
  }

  double Gap::band_chi2(const std::string &band) const
  {
    double s = 0.0;
    for (const auto &t : terms)
      if (t.band == band)
        s += t.chi2;
    return s;
  }

  void Gap::add(const Gap &o)
  {
    if (terms.empty())
      {
        *this = o;
        return;
      }
    for (std::size_t k = 0; k < terms.size() && k < o.terms.size(); ++k)
      {
        auto &t = terms[k];
        const auto &u = o.terms[k];
        const unsigned int n_all = t.n + u.n;
        if (n_all > 0)
          t.mean_residual =
            (t.mean_residual * t.n + u.mean_residual * u.n) / n_all;
        t.n = n_all;
        t.chi2 += u.chi2;
      }
    chi2 += o.chi2;
    n += o.n;
    log_det += o.log_det;
    residuals.insert(residuals.end(), o.residuals.begin(), o.residuals.end());
    sigmas.insert(sigmas.end(), o.sigmas.begin(), o.sigmas.end());
    for (const auto k : o.keys)
      keys.push_back(k + key_stride_target * n_targets);
    n_targets += o.n_targets;
  }

  void interpolate_model(const ModelCurve &model, const double gamma_percent,
                         double &modulus, double &damping_percent)
  {
    const auto c =
      log_curve(model.gamma_percent, model.modulus, model.damping_percent);
    double log_g;
    coupling::interpolate_log_strain(c, gamma_percent, log_g, damping_percent);
    modulus = std::isnan(log_g) ? log_g : std::exp(log_g);
  }

  namespace
  {
    /** A target point the model covers, with the model's values there. */
    struct CoveredPoint
    {
      std::size_t i;
      double log_g_model, d_model;
    };

    /** The target's points the model curve @p c covers, by increasing
     *  strain; a point a hair outside the model's strains (rounding of the
     *  measured amplitude) takes the end value. */
    std::vector<CoveredPoint>
    covered_points(const coupling::DegradationCurve &c,
                   const TargetCurve &target)
    {
      const double lo = c.gamma_percent.front(), hi = c.gamma_percent.back();
      std::vector<CoveredPoint> pts;
      std::vector<std::size_t> order(target.gamma_percent.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](auto a, auto b) {
        return target.gamma_percent[a] < target.gamma_percent[b];
      });
      for (const auto i : order)
        {
          const double x = target.gamma_percent[i];
          if (!(x > 0.0) || !(target.modulus[i] > 0.0))
            continue;
          double xx = x;
          if (x < lo && x > lo / 1.1)
            xx = lo;
          if (x > hi && x < hi * 1.1)
            xx = hi;
          double log_g, d;
          coupling::interpolate_log_strain(c, xx, log_g, d);
          if (!std::isnan(log_g) && !std::isnan(d))
            pts.push_back({i, log_g, d});
        }
      return pts;
    }

    /** The gap's terms, all empty: Gmax, then G (or G/G0) and D per band. */
    Gap empty_gap(const coupling::StrainBands &bands, const bool pointwise)
    {
      Gap g;
      g.n_targets = 1;
      g.terms.push_back({"Gmax", "Gmax", 0, 0.0, 0.0});
      for (const std::string q : {pointwise ? "G" : "G/G0", "D"})
        for (unsigned int b = 0; b < bands.n_bands(); ++b)
          g.terms.push_back({q, bands.names[b], 0, 0.0, 0.0});
      return g;
    }

    /** Adds residual @p r of noise @p sigma and its chi2 to term @p t (and,
     *  when recording, to the residual list under quantity and point). */
    void add_residual(Gap &g, GapTerm &t, const double r, const double sigma,
                      const double chi2, const long long quantity,
                      const std::size_t point, const bool record)
    {
      t.mean_residual += r;
      t.chi2 += chi2;
      ++t.n;
      if (!record)
        return;
      g.residuals.push_back(r);
      g.sigmas.push_back(sigma);
      g.keys.push_back(quantity * key_stride_quantity +
                       static_cast<long long>(point));
      g.log_det += std::log(sigma * sigma);
    }

    void add_residual(Gap &g, GapTerm &t, const double r, const double sigma,
                      const long long quantity, const std::size_t point,
                      const bool record)
    {
      add_residual(g, t, r, sigma, std::pow(r / sigma, 2), quantity, point,
                   record);
    }

    Gap internal_gap(const ModelCurve &model, const TargetCurve &target,
                     const GapNoise &noise, const coupling::StrainBands &bands,
                     const bool pointwise, const bool record = true)
    {
      Gap g = empty_gap(bands, pointwise);
      const unsigned int nb = bands.n_bands();
      const auto c =
        log_curve(model.gamma_percent, model.modulus, model.damping_percent);
      if (c.gamma_percent.empty())
        return g;
      const auto pts = covered_points(c, target);
      if (pts.empty())
        return g;
      const auto used = [&](const std::size_t i) {
        return target.use.empty() || target.use[i];
      };
      const CoveredPoint &p0 = pts.front();
      const double log_g0_target = std::log(target.modulus[p0.i]);
      if (used(p0.i) && !pointwise)
        add_residual(g, g.terms[0], p0.log_g_model - log_g0_target,
                     noise.sd_log_g0, 0, p0.i, record);
      for (std::size_t k = 0; k < pts.size(); ++k)
        {
          const auto &p = pts[k];
          if (!used(p.i))
            continue;
          const unsigned int b = bands.band_of(target.gamma_percent[p.i]);
          if (pointwise)
            {
              const double r = p.log_g_model - std::log(target.modulus[p.i]);
              const double var =
                std::pow(noise.sd_log_g0, 2) + std::pow(noise.sd_shape[b], 2);
              add_residual(g, g.terms[1 + b], r, std::sqrt(var), r * r / var, 1,
                           p.i, record);
            }
          else if (k > 0)
            add_residual(g, g.terms[1 + b],
                         (p.log_g_model - p0.log_g_model) -
                           (std::log(target.modulus[p.i]) - log_g0_target),
                         noise.sd_shape[b], 1, p.i, record);
          add_residual(g, g.terms[1 + nb + b],
                       p.d_model - target.damping_percent[p.i],
                       noise.sd_damping[b], 2, p.i, record);
        }
      for (auto &t : g.terms)
        {
          if (t.n > 0)
            t.mean_residual /= t.n;
          g.chi2 += t.chi2;
          g.n += t.n;
        }
      return g;
    }
  } // namespace

  Gap gap_between(const ModelCurve &model, const TargetCurve &target,
                  const GapNoise &noise, const coupling::StrainBands &bands)
  {
    return internal_gap(model, target, noise, bands, false);
  }

  double chi2_between(const ModelCurve &model, const TargetCurve &target,
                      const GapNoise &noise, const coupling::StrainBands &bands)
  {
    return internal_gap(model, target, noise, bands, false, false).chi2;
  }

  Gap pointwise_gap(const ModelCurve &model, const TargetCurve &target,
                    const GapNoise &noise, const coupling::StrainBands &bands)
  {
    return internal_gap(model, target, noise, bands, true);
  }

} // namespace torshear::gap
