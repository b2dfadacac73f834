#include "coupling/analysis/curve_comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace torshear::coupling
{
  unsigned int StrainBands::band_of(const double gamma) const
  {
    unsigned int b = 0;
    while (b < edges.size() && gamma >= edges[b])
      ++b;
    return b;
  }

  void interpolate_log_strain(const DegradationCurve &c, const double gamma,
                              double &ratio, double &damping)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    ratio = damping = nan;
    const auto &g = c.gamma_percent;
    if (g.empty() || gamma < g.front() || gamma > g.back())
      return;
    const auto it = std::lower_bound(g.begin(), g.end(), gamma);
    std::size_t k = static_cast<std::size_t>(it - g.begin());
    if (k == 0)
      {
        ratio = c.modulus_ratio[0];
        damping = c.damping_percent[0];
        return;
      }
    const double w = (std::log10(gamma) - std::log10(g[k - 1])) /
                     (std::log10(g[k]) - std::log10(g[k - 1]));
    ratio = (1.0 - w) * c.modulus_ratio[k - 1] + w * c.modulus_ratio[k];
    damping = (1.0 - w) * c.damping_percent[k - 1] + w * c.damping_percent[k];
  }

  std::vector<BandSpread>
  spread_between(const std::vector<DegradationCurve> &curves,
                 const StrainBands &bands)
  {
    std::vector<BandSpread> out(bands.n_bands());
    std::vector<double> ss_g(bands.n_bands(), 0.0), ss_d(bands.n_bands(), 0.0);
    std::vector<double> dof(bands.n_bands(), 0.0);
    for (unsigned int b = 0; b < bands.n_bands(); ++b)
      out[b].band = bands.names[b];
    for (int e = -60; e <= 10; ++e) // 1e-6 % ... 10 %
      {
        const double gamma = std::pow(10.0, e / 10.0);
        std::vector<double> g, d;
        for (const auto &c : curves)
          {
            double rg, rd;
            interpolate_log_strain(c, gamma, rg, rd);
            if (!std::isnan(rg))
              {
                g.push_back(rg);
                d.push_back(rd);
              }
          }
        if (g.size() < 2)
          continue;
        double mg = 0, md = 0;
        for (std::size_t k = 0; k < g.size(); ++k)
          {
            mg += g[k];
            md += d[k];
          }
        mg /= g.size();
        md /= d.size();
        const unsigned int b = bands.band_of(gamma);
        for (std::size_t k = 0; k < g.size(); ++k)
          {
            ss_g[b] += (g[k] - mg) * (g[k] - mg);
            ss_d[b] += (d[k] - md) * (d[k] - md);
          }
        dof[b] += g.size() - 1.0;
        ++out[b].n_points;
      }
    for (unsigned int b = 0; b < bands.n_bands(); ++b)
      if (dof[b] > 0)
        {
          out[b].sd_modulus_ratio = std::sqrt(ss_g[b] / dof[b]);
          out[b].sd_damping = std::sqrt(ss_d[b] / dof[b]);
        }
    return out;
  }

  std::vector<BandResidual> compare_curves(const DegradationCurve &reference,
                                           const DegradationCurve &model,
                                           const StrainBands &bands,
                                           const std::vector<BandSpread> &noise)
  {
    std::vector<BandResidual> out(bands.n_bands());
    std::vector<double> sg(bands.n_bands(), 0.0), sd(bands.n_bands(), 0.0);
    for (std::size_t k = 0; k < reference.gamma_percent.size(); ++k)
      {
        double rg, rd;
        interpolate_log_strain(model, reference.gamma_percent[k], rg, rd);
        if (std::isnan(rg))
          continue;
        const unsigned int b = bands.band_of(reference.gamma_percent[k]);
        sg[b] += std::pow(rg - reference.modulus_ratio[k], 2);
        sd[b] += std::pow(rd - reference.damping_percent[k], 2);
        ++out[b].n_points;
      }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (unsigned int b = 0; b < bands.n_bands(); ++b)
      {
        BandResidual &r = out[b];
        r.band = bands.names[b];
        if (r.n_points == 0)
          {
            r.rms_modulus_ratio = r.rms_damping = nan;
            r.normalised_modulus = r.normalised_damping = nan;
            continue;
          }
        r.rms_modulus_ratio = std::sqrt(sg[b] / r.n_points);
        r.rms_damping = std::sqrt(sd[b] / r.n_points);
        const bool has_noise = b < noise.size() && noise[b].n_points > 0;
        r.normalised_modulus =
          has_noise && noise[b].sd_modulus_ratio > 0 ?
            r.rms_modulus_ratio / noise[b].sd_modulus_ratio :
            nan;
        r.normalised_damping = has_noise && noise[b].sd_damping > 0 ?
                                 r.rms_damping / noise[b].sd_damping :
                                 nan;
        r.significant =
          r.normalised_modulus > 2.0 || r.normalised_damping > 2.0;
      }
    return out;
  }
} // namespace torshear::coupling
