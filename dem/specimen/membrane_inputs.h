#ifndef TORSHEAR_DEM_SPECIMEN_MEMBRANE_INPUTS_H
#define TORSHEAR_DEM_SPECIMEN_MEMBRANE_INPUTS_H

#include "common/keywords.h"

#include <deal.II/base/parameter_handler.h>

namespace torshear::dem
{
  /** @brief The membrane of phase 3 and the twist ('specimen/phase 3/
   * membrane'). */
  enum class MembraneKind
  {
    tethered, ///< the study's spheres tied to points in space
    fe        ///< a deal.II shell of latex (coupling/exchange)
  };
  constexpr KeywordTable<MembraneKind, 2> membrane_kind_keywords{
    {{MembraneKind::tethered, "tethered"}, {MembraneKind::fe, "fe"}}};

  /** @brief The FE membrane under compression ('fe membrane/wrinkling'). */
  enum class MembraneWrinkling
  {
    tension_field, ///< wrinkles: no compressive principal stress
    none           ///< an elastic sheet that carries compression
  };
  constexpr KeywordTable<MembraneWrinkling, 2> membrane_wrinkling_keywords{
    {{MembraneWrinkling::tension_field, "tension field"},
     {MembraneWrinkling::none, "none"}}};

  /** @brief The grains against the FE membrane ('fe membrane/contact'). */
  enum class MembraneContactLaw
  {
    node_penalty, ///< nodes pushed out of the grains (grains > cells)
    hertz         ///< Hertz against the deepest cell (grains < cells)
  };
  constexpr KeywordTable<MembraneContactLaw, 2> membrane_contact_keywords{
    {{MembraneContactLaw::node_penalty, "node penalty"},
     {MembraneContactLaw::hertz, "hertz"}}};

  /**
   * @brief The FE latex membrane ('specimen/phase 3/fe membrane';
   * docs/theory/membrane.md): a St Venant-Kirchhoff shell of the mould's
   * radius from the base to the cap's top, sealed to the base (its lowest
   * row of nodes) and to the cap's rim (every node beside the cap), under
   * the cell pressure. Plain numbers: the FE model is built from them in
   * coupling/exchange, which dem/ does not include.
   */
  struct FeMembraneInputs
  {
    double thickness = 3.0e-4;       ///< t [m]
    double young_modulus = 1.4e6;    ///< E_m [Pa] (ASTM D4767)
    double poisson_ratio = 0.5;      ///< [-] (rubber, incompressible)
    double density = 930.0;          ///< natural rubber latex [kg/m^3]
    unsigned int cells_around = 128; ///< cells around the circumference
    double mass_damping = 300.0;     ///< c of -c m v on the nodes [1/s]
    double restitution = 0.2;        ///< grain on membrane impacts [-]
    unsigned int substeps = 0;       ///< DEM steps per membrane step (0: auto)
    MembraneWrinkling wrinkling = MembraneWrinkling::tension_field;
    MembraneContactLaw contact = MembraneContactLaw::node_penalty;

    static void declare(dealii::ParameterHandler &prm);
    void parse(dealii::ParameterHandler &prm);
  };
} // namespace torshear::dem

#endif
