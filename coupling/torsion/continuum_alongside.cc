#include "coupling/torsion/continuum_alongside.h"

#include "fem/fem_parameters.h"
#include "fem/torsion_solver.h"

#include <deal.II/base/mpi.h>

#include <cmath>
#include <limits>
#include <memory>

namespace torshear::coupling
{
  double fit_reference_strain(const std::vector<double> &gamma,
                              const std::vector<double> &ratio,
                              const double fallback)
  {
    std::vector<double> g, r;
    for (std::size_t k = 0; k < gamma.size() && k < ratio.size(); ++k)
      if (std::isfinite(gamma[k]) && std::isfinite(ratio[k]) && gamma[k] > 0.0)
        {
          g.push_back(gamma[k]);
          r.push_back(ratio[k]);
        }
    if (g.size() < 2)
      return fallback;
    auto misfit = [&](const double log_gr) {
      const double gr = std::exp(log_gr);
      double s = 0.0;
      for (std::size_t k = 0; k < g.size(); ++k)
        {
          const double d = r[k] - 1.0 / (1.0 + g[k] / gr);
          s += d * d;
        }
      return s;
    };
    // log grid over 1e-8 .. 1, then golden section around the best node
    const double lo = std::log(1e-8), hi = std::log(1.0);
    const int n = 80;
    int best = 0;
    double best_value = std::numeric_limits<double>::max();
    for (int k = 0; k <= n; ++k)
      {
        const double v = misfit(lo + (hi - lo) * k / n);
        if (v < best_value)
          {
            best_value = v;
            best = k;
          }
      }
    double a = lo + (hi - lo) * std::max(0, best - 1) / n;
    double b = lo + (hi - lo) * std::min(n, best + 1) / n;
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 60; ++it)
      {
        const double c = b - phi * (b - a), d = a + phi * (b - a);
        if (misfit(c) < misfit(d))
          b = d;
        else
          a = c;
      }
    return std::exp(0.5 * (a + b));
  }

  std::vector<ContinuumProfile>
  run_continuum_alongside(const ContinuumAlongsideInput &in,
                          const unsigned int n_heights)
  {
    fem::FemParameters p;
    p.radius = in.radius;
    const double z0 = in.base_fraction * in.height;
    p.height = in.height - z0;
    p.band_height = in.band_fraction * in.height;
    p.refinements = in.refinements;
    p.law = fem::ShearStressLaw::Kind::hardin_drnevich;
    p.shear_modulus = in.shear_modulus;
    p.reference_pressure = in.confining_pressure;
    p.pressure_exponent = in.pressure_exponent;
    p.confining_pressure = in.confining_pressure;
    p.unit_weight = in.unit_weight;
    p.earth_pressure_coefficient = 1.0; // isotropic cell pressure
    p.reference_strain = in.reference_strain;
    p.representative_radius = in.representative_radius;
    p.write_vtu = false;
    p.validate();
    auto solve = [&](const fem::FemParameters &q, const double theta) {
      // monotonic to the peak (the backbone: a Masing cycle's peak lies
      // on it), in more steps when Newton fails (strongly nonlinear when
      // theta r / H is many gamma_r)
      std::unique_ptr<fem::TorsionSolver> solver;
      for (unsigned int steps = 8;; steps *= 4)
        try
          {
            solver = std::make_unique<fem::TorsionSolver>(q, MPI_COMM_SELF);
            for (unsigned int s = 1; s <= steps; ++s)
              solver->solve_twist(theta * s / steps, s);
            break;
          }
        catch (const std::exception &)
          {
            if (steps >= 512)
              throw;
          }
      ContinuumProfile c;
      c.theta = theta;
      // the lab's (and the DEM's) definition: gamma = theta r / H over the
      // whole height H, tau = r T / J
      c.modulus = solver->torque() * in.height / (q.polar_moment() * theta);
      const auto h = solver->height_profile(n_heights);
      for (std::size_t k = 0; k < h.z.size(); ++k)
        {
          c.z.push_back(h.z[k] + z0);
          c.twist.push_back(h.twist[k]);
          c.gamma.push_back(h.gamma[k]);
        }
      return c;
    };
    // G_ref such that the continuum's lab-way modulus at a tiny twist
    // equals the DEM's small-strain G (linear there: one rescaling)
    {
      fem::FemParameters q = p;
      q.law = fem::ShearStressLaw::Kind::elastic;
      const double tiny = 1e-3 * in.reference_strain * in.height /
                          (in.representative_radius * in.radius);
      const auto c = solve(q, tiny);
      p.shear_modulus = in.shear_modulus * in.shear_modulus / c.modulus;
    }
    std::vector<ContinuumProfile> out;
    for (const double theta : in.theta)
      {
        out.push_back(solve(p, theta));
        out.back().material_modulus = p.shear_modulus;
      }
    return out;
  }
} // namespace torshear::coupling
