#ifndef TORSHEAR_COUPLING_TORSION_TORSION_CASE_H
#define TORSHEAR_COUPLING_TORSION_TORSION_CASE_H

#include "dem/dem_parameters.h"
#include "dem/specimen/parameters.h"
#include "dem/specimen/torsion_test_parameters.h"

#include <string>

namespace torshear::coupling
{
  /** @brief A torsional test case as read from its .prm. */
  struct TorsionCase
  {
    std::string file;
    dem::DemParameters base;
    dem::SpecimenParameters specimen;
    dem::TorsionTestParameters test;
    std::string parameters_text;
  };
} // namespace torshear::coupling

#endif
