// Bad input: clear errors naming path, value, range; nothing written.
#include "../../common/case_loader.h"
#include "common/errors.h"
#include "dem/dem_parameters.h"
#include "dem/dem_solver.h"
#include "dem/particle_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace torshear;

namespace
{
  std::string parse_error(const std::string &text)
  {
    dealii::ParameterHandler prm;
    dem::DemParameters::declare(prm);
    const std::string file =
      (std::filesystem::temp_directory_path() /
       ("torshear_prm_test_" + std::to_string(std::hash<std::string>()(text)) +
        ".prm"))
        .string();
    {
      std::ofstream f(file);
      f << text;
    }
    try
      {
        dem::read_parameter_file(file, prm);
        dem::DemParameters p;
        p.parse(prm);
        dem::DemSolver s(p);
      }
    catch (const InputError &e)
      {
        std::filesystem::remove(file);
        return e.what();
      }
    std::filesystem::remove(file);
    return "";
  }
} // namespace

TEST(Parameters, OutOfRangeEntryNamesEntryValueAndRange)
{
  const auto m = parse_error("subsection dem\n subsection materials\n"
                             "  subsection material 0\n"
                             "   set friction = 3.5\n  end\n end\nend\n");
  EXPECT_NE(m.find("friction"), std::string::npos) << m;
  EXPECT_NE(m.find("3.5"), std::string::npos) << m;
  EXPECT_NE(m.find("0...2"), std::string::npos) << m;
}

TEST(Parameters, UnknownEntryIsNamed)
{
  const auto m =
    parse_error("subsection dem\n subsection simulation\n  set end tme = 1\n"
                " end\nend\n");
  EXPECT_NE(m.find("end tme"), std::string::npos) << m;
}

TEST(Parameters, MalformedVectorIsRefused)
{
  const auto m = parse_error(
    "subsection dem\n subsection simulation\n  set gravity = 0, -9.81\n end\nend\n");
  EXPECT_NE(m.find("gravity"), std::string::npos) << m;
}

TEST(Parameters, UnknownMaterialNameIsNamedWithTheDeclaredOnes)
{
  const auto m = parse_error("subsection dem\n subsection walls\n"
                             "  set number of planes = 1\n"
                             "  subsection plane 0\n   set material = steel\n"
                             "  end\n end\nend\n");
  EXPECT_NE(m.find("dem/walls/plane 0/material"), std::string::npos) << m;
  EXPECT_NE(m.find("glass"), std::string::npos) << m;
}

TEST(Parameters, TimeStepAboveTheStableOneIsRefusedWithTheRange)
{
  const auto m = parse_error(
    "subsection dem\n subsection simulation\n  set time step = 1e-3\n end\nend\n");
  EXPECT_NE(m.find("dem/simulation/time step"), std::string::npos) << m;
  EXPECT_NE(m.find("Rayleigh"), std::string::npos) << m;
}

TEST(Parameters, OverfullInsertionRegionIsRefused)
{
  const auto m = parse_error("subsection dem\n subsection particles\n"
                             "  subsection insertion\n"
                             "   set number of particles = 5000\n"
                             "  end\n end\nend\n");
  EXPECT_NE(m.find("number of particles"), std::string::npos) << m;
}

TEST(ParticleCsv, BadRowsNameFileAndLine)
{
  dem::MaterialTable t;
  dem::Material g;
  g.name = "glass";
  t.set_materials({g});
  const std::string file =
    (std::filesystem::temp_directory_path() / "torshear_bad_particles.csv")
      .string();
  auto expect_error = [&](const std::string &body, const std::string &needle) {
    {
      std::ofstream f(file);
      f << body;
    }
    dem::ParticleArrays p;
    try
      {
        dem::read_particle_csv(file, t, p);
        ADD_FAILURE() << "no error for " << body;
      }
    catch (const InputError &e)
      {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
          << e.what();
        EXPECT_EQ(p.size(), 0u);
      }
  };
  const std::string h = std::string(dem::particle_csv_header) + "\n";
  expect_error("x,y,z\n", ":1: the header");
  expect_error(h + "0,0,0,0,0,0,0,0,0,0.001\n", ":2: 10 cells");
  expect_error(
    h + "0,0,0,0,0,0,0,0,0,0.001,glass\n0,0,zz,0,0,0,0,0,0,1e-3,glass\n",
    ":3: column 'z': 'zz' is not a number");
  expect_error(h + "0,0,0,0,0,0,0,0,0,-1,glass\n", "radius");
  expect_error(h + "0,0,0,0,0,0,0,0,0,1e-3,steel\n", "steel");
  expect_error(h + "nan,0,0,0,0,0,0,0,0,1e-3,glass\n", "finite");
  std::filesystem::remove(file);
}
