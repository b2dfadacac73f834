#ifndef TORSHEAR_DEM_SPECIMEN_PARAMETERS_H
#define TORSHEAR_DEM_SPECIMEN_PARAMETERS_H

#include "common/keywords.h"
#include "dem/specimen/cap_inputs.h"
#include "dem/specimen/membrane_inputs.h"

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace torshear::dem
{
  /** @brief Stop rule of a settling stage: at rest, or out of time. */
  struct StageTiming
  {
    double min_time = 0.01; ///< simulated time before the rest test [s]
    double max_time = 0.1;  ///< stage ends here even if not at rest [s]
  };

  /** @brief The cap ('specimen/phase 2/cap'). */
  enum class CapKind
  {
    clump, ///< the study's 3 discs x 16 rings
    plate, ///< a single disc of the same rings
    fe     ///< the clump, turned through an elastic FE cap ('fe cap')
  };
  constexpr KeywordTable<CapKind, 3> cap_kind_keywords{
    {{CapKind::clump, "clump"},
     {CapKind::plate, "plate"},
     {CapKind::fe, "fe"}}};

  /** @brief Where each membrane sphere is tethered. */
  enum class TetherReference
  {
    wrapped, ///< where it was placed
    cylinder ///< on the mould's cylinder
  };
  constexpr KeywordTable<TetherReference, 2> tether_reference_keywords{
    {{TetherReference::wrapped, "wrapped"},
     {TetherReference::cylinder, "cylinder"}}};

  /** @brief Which membrane spheres move with the cap's rigid body. */
  enum class MembraneSeal
  {
    cap, ///< those beside the cap (the lab's O-ring)
    band ///< those beside the glued band too
  };
  constexpr KeywordTable<MembraneSeal, 2> membrane_seal_keywords{
    {{MembraneSeal::cap, "cap"}, {MembraneSeal::band, "band"}}};

  /**
   * @brief The three preparation phases of the torsional shear specimen
   * ('specimen' subsection; docs/theory/specimen.md, "Preparation"). The
   * 'dem' subsection of the same file holds the soil and wall materials,
   * the law, the time step and the phase-1 insertion.
   */
  struct SpecimenParameters
  {
    std::string soil_material = "glass"; ///< name in dem/materials
    double confining_pressure = 100.0e3; ///< p on cap and membrane [Pa]
    double test_friction = 0.2;          ///< soil mu from phase 2 on [-]
    double rest_speed = 2.0e-3;          ///< rms speed "at rest" [m/s]
    double rest_check_interval = 2.0e-3; ///< [s]

    // phase 1: deposition
    StageTiming deposition{0.1, 0.6};

    // phase 2: cap (seated under the ramped load, then the band is glued)
    CapKind cap_kind = CapKind::clump;
    FeCapInputs fe_cap;                  ///< when cap = fe
    double cap_mass = 0.5;               ///< actuator mass [kg]
    double cap_sphere_diameter = 1.0e-3; ///< [m]
    double cap_outer_radius = 23.5e-3;   ///< centre radius of ring 1 [m]
    double cap_inner_radius = 1.0e-3;    ///< centre radius of ring 16 [m]
    unsigned int cap_rings = 16;
    unsigned int cap_discs = 3;      ///< plate: 1
    double cap_spacing = 1.5e-3;     ///< along each ring [m]
    double load_ramp_time = 5.0e-3;  ///< linear ramp of p A [s]
    double band_fraction = 0.1;      ///< glued top band / height [-]
    double base_band_fraction = 0.1; ///< fixed bottom band / height [-]
    StageTiming seating{0.01, 0.05};
    StageTiming gluing{0.005, 0.03};

    // phase 3: membrane (the rigid wall is removed at its start)
    unsigned int membrane_rings = 110;
    unsigned int membrane_per_ring = 154;
    double membrane_diameter = 1.0e-3;     ///< [m]
    double membrane_height = 0.11;         ///< [m]
    double membrane_density = 1000.0;      ///< [kg/m^3]
    double membrane_young_modulus = 1.0e9; ///< [Pa]
    double tether_stiffness = 100.0;       ///< k [N/m]
    double membrane_damping_ratio = 1.0;   ///< drag / critical of tether [-]
    TetherReference tether_reference = TetherReference::wrapped;
    MembraneSeal membrane_seal = MembraneSeal::cap;
    double membrane_servo_time = 5.0e-3;    ///< 0: constant inward force [s]
    double membrane_servo_tolerance = 0.01; ///< rest: servo error below [-]
    MembraneKind membrane = MembraneKind::tethered;
    FeMembraneInputs fe_membrane; ///< when membrane = fe
    StageTiming confinement{0.01, 0.05};

    static void declare(dealii::ParameterHandler &prm);
    /** @brief Reads the entries, then validate(). */
    void parse(dealii::ParameterHandler &prm);

    /**
     * @brief The checks between entries (the ranges of single entries are
     * the patterns'): InputError naming the entry, its value and the allowed
     * range. The checks that need the mould (the 'dem' subsection) are the
     * SpecimenBuilder's.
     */
    void validate() const;
  };
} // namespace torshear::dem

#endif
