// Shared by the subcommands: .prm file -> validated DEM parameters.
#include "apps/commands.h"
#include "coupling/analysis/curves_parameters.h"
#include "coupling/gap/parameters.h"
#include "dem/specimen/parameters.h"
#include "dem/specimen/torsion_test_parameters.h"
#include "fem/fem_parameters.h"

namespace torshear::apps
{
  std::string directory_of(const std::string &path)
  {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? "." : path.substr(0, slash);
  }

  void declare_all_parameters(dealii::ParameterHandler &prm)
  {
    dem::DemParameters::declare(prm);
    dem::SpecimenParameters::declare(prm);
    dem::TorsionTestParameters::declare(prm);
    coupling::CurvesParameters::declare(prm);
    gap::GapParameters::declare(prm);
    fem::FemParameters::declare(prm);
  }

  dem::DemParameters load_specimen_case(const std::string &file,
                                        dealii::ParameterHandler &prm,
                                        dem::SpecimenParameters &specimen,
                                        dem::TorsionTestParameters &test)
  {
    dem::DemParameters::declare(prm);
    dem::SpecimenParameters::declare(prm);
    dem::TorsionTestParameters::declare(prm);
    dem::read_parameter_file(file, prm);
    dem::DemParameters base;
    dem::parse_entries(file, [&] { base.parse(prm); });
    base.input_directory = directory_of(file);
    base.validate();
    dem::parse_entries(file, [&] { specimen.parse(prm); });
    dem::parse_entries(file, [&] { test.parse(prm); });
    return base;
  }

  dem::DemParameters load_dem_parameters(const std::string &file,
                                         dealii::ParameterHandler &prm)
  {
    dem::DemParameters::declare(prm);
    dem::read_parameter_file(file, prm);
    dem::DemParameters parameters;
    dem::parse_entries(file, [&] { parameters.parse(prm); });
    parameters.input_directory = directory_of(file);
    parameters.validate();
    return parameters;
  }
} // namespace torshear::apps
