#include "fuzz_seeds.h"

#include "dem/dem_solver.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace torshear::fuzz
{
  namespace fs = std::filesystem;

  namespace
  {
    std::string read_file(const fs::path &file)
    {
      std::ifstream f(file, std::ios::binary);
      std::stringstream s;
      s << f.rdbuf();
      return s.str();
    }

  } // namespace

  std::string absolute_paths(const std::string &text,
                             const std::string &directory)
  {
    const fs::path dir(directory);
    static const std::regex line(R"(^(\s*set [^=]+=\s*)(.*)$)");
    static const std::regex token(R"([A-Za-z0-9_./-]+)");
    std::istringstream in(text);
    std::ostringstream out;
    std::string l;
    while (std::getline(in, l))
      {
        std::smatch m;
        // libstdc++'s regex recurses per character: a mutated line of
        // 100 000 characters would overflow the stack (and holds no path)
        if (l.size() < 1000 && std::regex_match(l, m, line))
          {
            const std::string value = m[2].str();
            std::string done;
            std::size_t tail = 0;
            for (std::sregex_iterator t(value.begin(), value.end(), token), e;
                 t != e; ++t)
              {
                const std::string v = t->str();
                const bool path = fs::path(v).is_relative() &&
                                  v.find('.') != std::string::npos &&
                                  fs::exists(dir / v);
                done += value.substr(tail, t->position() - tail) +
                        (path ? fs::absolute(dir / v).string() : v);
                tail = t->position() + t->length();
              }
            l = m[1].str() + done + value.substr(tail);
          }
        out << l << '\n';
      }
    return out.str();
  }

  namespace
  {
    std::vector<Seed> seeds(const std::string &source,
                            const std::vector<std::string> &files,
                            const bool absolute)
    {
      std::vector<Seed> s;
      for (const auto &f : files)
        {
          const fs::path p = fs::path(source) / f;
          const std::string text = read_file(p);
          s.push_back({p.filename().string(), text,
                       absolute ? p.parent_path().string() : std::string()});
        }
      return s;
    }
  } // namespace

  std::vector<Seed> prm_seeds(const std::string &source)
  {
    return seeds(source,
                 {"tests/data/specimen_small.prm",
                  "tests/data/restart_case.prm",
                  "tests/data/continuum_small.prm", "examples/lab_curves.prm",
                  "examples/verification/chung_ooi_test1.prm",
                  "examples/g1_gap.prm"},
                 true);
  }

  std::vector<Seed> particle_seeds(const std::string &source)
  {
    return seeds(source, {"examples/verification/angular_momentum.csv"}, false);
  }

  dem::MaterialTable seed_materials()
  {
    dem::MaterialTable t;
    t.set_materials({dem::Material{}}); // glass
    return t;
  }

  std::vector<Seed> lab_seeds(const std::string &source)
  {
    return seeds(source, {"data/lab/lab_tests.csv"}, false);
  }

  Seed loop_seed()
  {
    std::ostringstream s;
    s.precision(12);
    s << "# a lagging sinusoid; SI units\ntime,gamma,tau\n";
    const double f = 10.0, lag = 0.05;
    for (int k = 0; k <= 150; ++k)
      {
        const double t = k / (50.0 * f), w = 2.0 * M_PI * f * t;
        s << t << ',' << 1e-4 * std::sin(w) << ',' << 1e4 * std::sin(w - lag)
          << '\n';
      }
    return {"series.csv", s.str(), std::string()};
  }

  CheckpointSeed checkpoint_seed(const std::string &work)
  {
    CheckpointSeed c;
    c.parameters.materials = {dem::Material{}};
    c.parameters.insertion.material = "glass";
    c.parameters.gravity = {{0.0, 0.0, -9.81}};
    c.parameters.n_threads = 1;
    for (int k = 0; k < 27; ++k)
      c.particles.add(k, 3e-3 * (k % 3), 3e-3 * ((k / 3) % 3), 3e-3 * (k / 9),
                      1e-3, 2500.0, 0);
    dem::DemSolver solver(c.parameters, &c.particles);
    solver.run_steps(10);
    const std::string file = work + "/seed_checkpoint.h5";
    solver.save_checkpoint(file);
    c.bytes = read_file(file);
    fs::remove(file);
    return c;
  }
} // namespace torshear::fuzz
