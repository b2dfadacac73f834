// torshear measure CASE.prm [--state STATE.csv] [--slabs N]: stress and void
// ratio profile of a particle state (default: the case's own particles) in
// horizontal slabs of the case's cylinder, against the geostatic overburden.
#include "apps/commands.h"
#include "common/errors.h"
#include "dem/dem_solver.h"
#include "dem/specimen/measurement.h"

#include <cmath>
#include <iostream>

namespace torshear::apps
{
  int measure_command(const std::vector<std::string> &args)
  {
    const std::string usage =
      "usage: torshear measure CASE.prm [--state STATE.csv] [--slabs N]";
    if (args.empty())
      throw InputError(usage);
    std::string state;
    unsigned int n_slabs = 10;
    for (std::size_t k = 1; k < args.size(); ++k)
      if (args[k] == "--state" && k + 1 < args.size())
        state = args[++k];
      else if (args[k] == "--slabs" && k + 1 < args.size())
        {
          const std::string v = args[++k];
          char *end = nullptr;
          const long n = std::strtol(v.c_str(), &end, 10);
          if (*end != '\0' || n < 1 || n > 1000)
            throw InputError("'--slabs' = " + v +
                             " is outside the allowed range [1, 1000].");
          n_slabs = static_cast<unsigned int>(n);
        }
      else
        throw InputError("unknown argument '" + args[k] + "'. " + usage);
    dealii::ParameterHandler prm;
    auto parameters = load_dem_parameters(args[0], prm);
    if (!state.empty())
      {
        parameters.particle_source = dem::ParticleSource::csv;
        parameters.csv_file = state;
        parameters.input_directory = ".";
      }
    if (parameters.cylinders.empty())
      throw InputError("'dem/walls/number of cylinders' = 0: the profile is "
                       "measured in the cylinder of the case.");
    const dem::DemSolver solver(parameters);
    // particle pairs for the coordination, walls added for the stress
    const auto &p = solver.particles();
    const auto contacts = solver.contact_forces();
    auto with_walls = contacts;
    for (const auto &c : solver.wall_contact_forces())
      with_walls.push_back(c);
    const double r = parameters.cylinders[0].wall.radius;
    const double area = M_PI * r * r, g = std::abs(parameters.gravity[2]);
    double top = 0.0;
    for (unsigned int i = 0; i < p.n_local; ++i)
      top = std::max(top, p.z[i] + p.radius[i]);
    std::cout << "# slabs of the cylinder (R = " << r
              << " m); sigma_zz and p from Love-Weber particle stresses with "
                 "the porosity correction, geostatic = g/A sum of m above z\n"
              << "z_mid,sigma_zz_Pa,mean_stress_Pa,geostatic_Pa,void_ratio,"
                 "coordination\n";
    std::cout.precision(6);
    const double h = top / n_slabs;
    for (unsigned int k = 0; k < n_slabs; ++k)
      {
        const double z0 = k * h, z1 = (k + 1) * h;
        auto inside = [&](double, double, double z) {
          return z >= z0 && z < z1;
        };
        const auto s = dem::local_stress(p, with_walls, inside, area * h);
        double solid = 0.0;
        unsigned int n = 0, c = 0;
        for (unsigned int i = 0; i < p.n_local; ++i)
          if (inside(0, 0, p.z[i]))
            {
              solid += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
              ++n;
            }
        for (const auto &k2 : contacts)
          c += inside(0, 0, k2.zi) + inside(0, 0, k2.zj);
        std::cout << 0.5 * (z0 + z1) << ',' << -s[8] << ','
                  << dem::mean_stress(s) << ','
                  << dem::overburden(p, 0.5 * (z0 + z1), area, g) << ','
                  << (solid > 0 ? area * h / solid - 1.0 : NAN) << ','
                  << (n > 0 ? double(c) / n : 0.0) << '\n';
      }
    return 0;
  }
} // namespace torshear::apps
