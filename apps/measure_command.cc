// torshear measure CASE.prm [--state STATE.csv] [--slabs N]: stress and void
// ratio profile of a particle state (default: the case's own particles) in
// horizontal slabs of the case's cylinder, against the geostatic overburden.
#include "apps/commands.h"
#include "common/errors.h"
#include "dem/dem_solver.h"
#include "dem/specimen/measurement.h"

#include <cmath>
#include <iostream>
#include <memory>

namespace torshear::apps
{
  namespace
  {
    struct MeasureArguments
    {
      std::string file, state;
      unsigned int n_slabs = 10;
    };

    int run(const MeasureArguments &a)
    {
      const unsigned int n_slabs = a.n_slabs;
      dealii::ParameterHandler prm;
      auto parameters = load_dem_parameters(a.file, prm);
      if (!a.state.empty())
        {
          parameters.particle_source = dem::ParticleSource::csv;
          parameters.csv_file = a.state;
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
  } // namespace

  Command add_measure_command(CLI::App &front)
  {
    auto a = std::make_shared<MeasureArguments>();
    CLI::App *c = add_subcommand(
      front, "measure",
      "Stress and void ratio profile of a particle state in horizontal slabs "
      "of the case's cylinder, against the geostatic overburden (CSV on "
      "standard output).",
      "torshear measure examples/g1_ts_test.prm --state "
      "output/g1_ts/phase3_state.csv --slabs 10");
    add_case_file(*c, a->file, "the case whose cylinder is measured");
    c->add_option("--state", a->state,
                  "particle CSV to measure instead of the case's own "
                  "particles")
      ->type_name("STATE.csv");
    c->add_option("--slabs", a->n_slabs, "number of slabs")
      ->capture_default_str()
      ->check(integer_in(1, 1000, "slabs along the height"))
      ->type_name("N");
    return {c, [a] { return run(*a); }, Distribution::one_rank, false};
  }
} // namespace torshear::apps
