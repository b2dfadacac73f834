#include "dem/material_table.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>

namespace torshear::dem
{
  double damping_beta(const double restitution)
  {
    if (restitution >= 1.0)
      return 0.0;
    const double log_e = std::log(restitution);
    return log_e / std::sqrt(log_e * log_e + M_PI * M_PI);
  }

  PairProperties mix(const Material &a, const Material &b)
  {
    PairProperties p;
    // eq. (1): 1/Y* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b
    p.e_star =
      1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus +
             (1.0 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus);
    // eq. (2): 1/G* = 2(2 - nu_a)(1 + nu_a)/E_a + 2(2 - nu_b)(1 + nu_b)/E_b
    p.g_star = 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) /
                        a.young_modulus +
                      2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) /
                        b.young_modulus);
    // eq. (3): the pair takes the smaller restitution, friction and rolling
    // friction of the two (a frictionless wall makes every contact with it
    // frictionless).
    p.beta = damping_beta(std::min(a.restitution, b.restitution));
    p.friction = std::min(a.friction, b.friction);
    p.rolling_friction = std::min(a.rolling_friction, b.rolling_friction);
    return p;
  }

  void MaterialTable::set_materials(const std::vector<Material> &materials)
  {
    materials_ = materials;
    const unsigned int n = n_types();
    pairs_.resize(n * n);
    for (unsigned int a = 0; a < n; ++a)
      for (unsigned int b = 0; b < n; ++b)
        pairs_[a * n + b] = mix(materials_[a], materials_[b]);
  }

  unsigned int MaterialTable::index_of(const std::string &name,
                                       const std::string &parameter_path) const
  {
    for (unsigned int t = 0; t < n_types(); ++t)
      if (materials_[t].name == name)
        return t;
    std::string known;
    for (const auto &m : materials_)
      known += (known.empty() ? "" : ", ") + m.name;
    throw InputError("'" + parameter_path + "' = " + name +
                     " names no declared material; declared: {" + known + "}.");
  }
} // namespace torshear::dem
