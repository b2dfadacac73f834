#include "coupling/gap/emulation_error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace torshear::gap
{
  EmulationError emulation_error(const ResponseLibrary &library,
                                 const coupling::StrainBands &bands)
  {
    const unsigned int nb = bands.n_bands();
    // unit noise: the chi2 of a term is its sum of squared raw residuals
    GapNoise unit;
    unit.sd_log_g0 = 1.0;
    unit.sd_shape.assign(nb, 1.0);
    unit.sd_damping.assign(nb, 1.0);
    double ss_g0 = 0.0;
    unsigned int n_g0 = 0;
    std::vector<double> ss_shape(nb, 0.0), ss_d(nb, 0.0);
    std::vector<unsigned int> n_shape(nb, 0), n_d(nb, 0);
    EmulationError e;
    for (const auto &r : library.effects)
      {
        if (r.spec.level != EffectLevel::dem)
          continue;
        for (std::size_t k = 1; k + 1 < r.values.size(); ++k)
          {
            ResponseLibrary without = library;
            EffectResponse &w = without.effects[&r - library.effects.data()];
            w.values.erase(w.values.begin() + k);
            w.curves.erase(w.curves.begin() + k);
            const ModelCurve emulated =
              emulate(without, {{r.spec.name, r.values[k]}});
            TargetCurve run;
            run.gamma_percent = r.curves[k].gamma_percent;
            run.modulus = r.curves[k].modulus;
            run.damping_percent = r.curves[k].damping_percent;
            const Gap g = gap_between(emulated, run, unit, bands);
            for (const auto &t : g.terms)
              {
                if (t.quantity == "Gmax")
                  {
                    ss_g0 += t.chi2;
                    n_g0 += t.n;
                    continue;
                  }
                const auto b = static_cast<std::size_t>(
                  std::find(bands.names.begin(), bands.names.end(), t.band) -
                  bands.names.begin());
                if (b >= nb)
                  continue;
                (t.quantity == "D" ? ss_d : ss_shape)[b] += t.chi2;
                (t.quantity == "D" ? n_d : n_shape)[b] += t.n;
              }
            std::ostringstream s;
            s << r.spec.name << '=' << r.values[k];
            e.left_out.push_back(s.str());
          }
      }
    const auto rms = [](const double ss, const unsigned int n) {
      return n > 0 ? std::sqrt(ss / n) : 0.0;
    };
    e.log_g0 = rms(ss_g0, n_g0);
    for (unsigned int b = 0; b < nb; ++b)
      {
        e.shape.push_back(rms(ss_shape[b], n_shape[b]));
        e.damping.push_back(rms(ss_d[b], n_d[b]));
      }
    return e;
  }

  GapNoise twin_noise_floor(const GapNoise &floor, const EmulationError &e,
                            const double min_log, const double min_damping)
  {
    GapNoise n;
    n.lab_log_g0 = floor.lab_log_g0;
    n.dem_log_g0 = e.log_g0;
    n.sd_log_g0 = std::max(min_log, std::hypot(n.lab_log_g0, n.dem_log_g0));
    for (std::size_t b = 0; b < floor.lab_shape.size(); ++b)
      {
        n.lab_shape.push_back(floor.lab_shape[b]);
        n.lab_damping.push_back(floor.lab_damping[b]);
        n.dem_shape.push_back(b < e.shape.size() ? e.shape[b] : 0.0);
        n.dem_damping.push_back(b < e.damping.size() ? e.damping[b] : 0.0);
        n.sd_shape.push_back(
          std::max(min_log, std::hypot(n.lab_shape[b], n.dem_shape[b])));
        n.sd_damping.push_back(
          std::max(min_damping,
                   std::hypot(n.lab_damping[b], n.dem_damping[b])));
      }
    return n;
  }

  GapNoise emulated_noise_floor(const GapNoise &floor, const EmulationError &e)
  {
    GapNoise n = floor;
    n.dem_log_g0 = std::hypot(floor.dem_log_g0, e.log_g0);
    n.sd_log_g0 = std::hypot(floor.sd_log_g0, e.log_g0);
    for (std::size_t b = 0; b < n.sd_shape.size(); ++b)
      {
        const double es = b < e.shape.size() ? e.shape[b] : 0.0,
                     ed = b < e.damping.size() ? e.damping[b] : 0.0;
        n.dem_shape[b] = std::hypot(floor.dem_shape[b], es);
        n.dem_damping[b] = std::hypot(floor.dem_damping[b], ed);
        n.sd_shape[b] = std::hypot(floor.sd_shape[b], es);
        n.sd_damping[b] = std::hypot(floor.sd_damping[b], ed);
      }
    return n;
  }

  GapNoise lab_spread(const GapNoise &floor, const double min_log,
                      const double min_damping)
  {
    return twin_noise_floor(floor, EmulationError{}, min_log, min_damping);
  }
} // namespace torshear::gap
