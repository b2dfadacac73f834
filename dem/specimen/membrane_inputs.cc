#include "dem/specimen/membrane_inputs.h"

#include "common/default_text.h"

namespace torshear::dem
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void FeMembraneInputs::declare(dealii::ParameterHandler &prm)
  {
    const FeMembraneInputs d;
    prm.enter_subsection("fe membrane");
    prm.declare_entry("thickness", default_text(d.thickness),
                      Double(1.0e-6, 1.0e-2),
                      "Latex membrane thickness t; 0.3 mm is a standard "
                      "triaxial membrane [m]. Range [1e-6, 1e-2].");
    prm.declare_entry("young modulus", default_text(d.young_modulus),
                      Double(1.0e4, 1.0e9),
                      "E_m of the latex; 1400 kPa is the value of the "
                      "membrane correction of ASTM D4767 [Pa]. Range "
                      "[1e4, 1e9].");
    prm.declare_entry("poisson ratio", default_text(d.poisson_ratio),
                      Double(0.0, 0.5),
                      "Rubber is incompressible (0.5) [-]. Range [0, 0.5].");
    prm.declare_entry("density", default_text(d.density), Double(100.0, 1.0e4),
                      "Natural rubber latex [kg/m^3]. Range [100, 1e4].");
    prm.declare_entry("cells around", default_text(d.cells_around),
                      Integer(8, 4096),
                      "Cells around the circumference; along the height the "
                      "cells are as near square as the height allows; with "
                      "'contact' = node penalty no cell may be wider than "
                      "the smallest grain radius (checked): 128 gives the "
                      "G1 specimen 1.23 mm cells (smallest radius "
                      "1.43 mm), G2 (0.5 mm) needs 315 [-]. "
                      "Range [8, 4096].");
    prm.declare_entry("mass damping", default_text(d.mass_damping),
                      Double(0.0, 1.0e5),
                      "c of the nodal drag -c m v (the cell fluid; it brings "
                      "the membrane's own vibration to rest) [1/s]. Range "
                      "[0, 1e5].");
    prm.declare_entry("restitution", default_text(d.restitution),
                      Double(0.01, 1.0),
                      "Coefficient of restitution of a grain's impact on the "
                      "membrane (the DEM's viscoelastic dashpot; 1: none) "
                      "[-]. Range [0.01, 1].");
    prm.declare_entry("substeps", default_text(d.substeps), Integer(0, 100000),
                      "DEM steps per evaluation of the membrane's internal "
                      "and pressure forces; 0: adaptive, after each "
                      "membrane step the longest cycle that keeps 0.8 of "
                      "its stable step and of half its stiffest contact's "
                      "period [-]. Range [0, 1e5].");
    prm.declare_entry("wrinkling",
                      keyword_of(membrane_wrinkling_keywords, d.wrinkling),
                      dealii::Patterns::Selection(
                        selection_pattern(membrane_wrinkling_keywords)),
                      "tension field = the sheet wrinkles instead of carrying "
                      "compression (a latex membrane has no bending "
                      "stiffness; under the cell pressure its hoop stress "
                      "would be compressive, and an elastic sheet in "
                      "compression buckles cell by cell); none = it carries "
                      "compression as an elastic sheet [-].");
    prm.declare_entry(
      "contact", keyword_of(membrane_contact_keywords, d.contact),
      dealii::Patterns::Selection(selection_pattern(membrane_contact_keywords)),
      "node penalty = each node inside a grain is pushed out, F = (E_m / t) "
      "A_n delta (the latex layer compressed across its thickness; needs "
      "cells no wider than the smallest grain's radius, checked); hertz "
      "= "
      "Hertz of the grain against the cell it overlaps most, E* of glass on "
      "latex (for grains smaller than the cells) [-].");
    prm.leave_subsection();
  }

  void FeMembraneInputs::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("fe membrane");
    thickness = prm.get_double("thickness");
    young_modulus = prm.get_double("young modulus");
    poisson_ratio = prm.get_double("poisson ratio");
    density = prm.get_double("density");
    cells_around = prm.get_integer("cells around");
    mass_damping = prm.get_double("mass damping");
    restitution = prm.get_double("restitution");
    substeps = prm.get_integer("substeps");
    contact = from_keyword(membrane_contact_keywords, prm.get("contact"),
                           "specimen/phase 3/fe membrane/contact");
    wrinkling = from_keyword(membrane_wrinkling_keywords, prm.get("wrinkling"),
                             "specimen/phase 3/fe membrane/wrinkling");
    prm.leave_subsection();
  }
} // namespace torshear::dem
