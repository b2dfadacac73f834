#include "dem/specimen/cap_inputs.h"

#include "common/default_text.h"

namespace torshear::dem
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void FeCapInputs::declare(dealii::ParameterHandler &prm)
  {
    const FeCapInputs d;
    prm.enter_subsection("fe cap");
    prm.declare_entry("height", default_text(d.height), Double(1.0e-4, 1.0),
                      "Height of the cap's solid between the drive (its top "
                      "face) and the glued band (its lower face); its radius "
                      "is the specimen's [m]. Range [1e-4, 1].");
    prm.declare_entry("young modulus", default_text(d.young_modulus),
                      Double(1.0e6, 1.0e13),
                      "E of the cap; 68.9 GPa is aluminium 6061-T6 (ASM "
                      "handbook), brass about 100 GPa, steel 200 GPa [Pa]. "
                      "Range [1e6, 1e13].");
    prm.declare_entry("poisson ratio", default_text(d.poisson_ratio),
                      Double(0.0, 0.49),
                      "[-]. Range [0, 0.49] (a compressible solid: the "
                      "displacement elements lock near 0.5).");
    prm.declare_entry("degree", default_text(d.degree), Integer(1, 4),
                      "Polynomial degree of the displacement elements [-]. "
                      "Range [1, 4].");
    prm.declare_entry("refinements", default_text(d.refinements), Integer(0, 4),
                      "Global refinements of deal.II's cylinder mesh [-]. "
                      "Range [0, 4].");
    prm.leave_subsection();
  }

  void FeCapInputs::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("fe cap");
    height = prm.get_double("height");
    young_modulus = prm.get_double("young modulus");
    poisson_ratio = prm.get_double("poisson ratio");
    degree = prm.get_integer("degree");
    refinements = prm.get_integer("refinements");
    prm.leave_subsection();
  }
} // namespace torshear::dem
