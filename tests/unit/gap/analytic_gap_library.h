// An analytic model with known answers for the gap machinery's tests:
// hyperbolic curves whose G0, reference strain and damping floor are the
// "effects".
#ifndef TORSHEAR_TESTS_ANALYTIC_GAP_LIBRARY_H
#define TORSHEAR_TESTS_ANALYTIC_GAP_LIBRARY_H

#include "coupling/gap/attribution.h"

#include <cmath>
#include <string>
#include <vector>

namespace analytic_gap
{
  using namespace torshear;
  inline const std::vector<double> strains{1e-4, 4e-4, 1e-3, 4e-3, 1e-2, 4e-2};

  // G0 scale a, reference strain b [%], damping floor c [%]
  inline gap::ModelCurve hyperbolic(const double a, const double b,
                                    const double c)
  {
    gap::ModelCurve m;
    m.source = "analytic";
    for (const double g : strains)
      {
        const double ratio = 1.0 / (1.0 + g / b);
        m.gamma_percent.push_back(g);
        m.modulus.push_back(100e6 * a * ratio);
        m.damping_percent.push_back(c + 20.0 * (1.0 - ratio));
      }
    return m;
  }

  inline gap::EffectResponse response(const std::string &name,
                                      const double base, const double lo,
                                      const double hi, const int which)
  {
    gap::EffectResponse r;
    r.spec.name = name;
    r.spec.baseline = base;
    r.spec.low = lo;
    r.spec.high = hi;
    for (int k = 0; k <= 4; ++k)
      {
        const double v = lo + (hi - lo) * k / 4.0;
        r.values.push_back(v);
        r.curves.push_back(hyperbolic(which == 0 ? v : 1.0,
                                      which == 1 ? v : 0.02,
                                      which == 2 ? v : 1.0));
      }
    return r;
  }

  inline gap::ResponseLibrary library()
  {
    gap::ResponseLibrary l;
    l.model = "analytic";
    l.baseline = hyperbolic(1.0, 0.02, 1.0);
    l.effects.push_back(response("stiffness", 1.0, 0.5, 1.0, 0));
    l.effects.push_back(response("reference strain", 0.02, 0.01, 0.05, 1));
    l.effects.push_back(response("damping floor", 1.0, 1.0, 5.0, 2));
    return l;
  }

  inline gap::GapNoise noise(const double sg, const double sd)
  {
    gap::GapNoise n;
    n.sd_log_g0 = sg;
    n.sd_shape.assign(3, sg);
    n.sd_damping.assign(3, sd);
    return n;
  }

  inline gap::TargetCurve target(const gap::ModelCurve &m)
  {
    gap::TargetCurve t;
    t.gamma_percent = m.gamma_percent;
    t.modulus = m.modulus;
    t.damping_percent = m.damping_percent;
    return t;
  }

  inline const std::vector<std::string> names{"stiffness", "reference strain",
                                              "damping floor"};
} // namespace analytic_gap

#endif
