#include "dem/specimen/parameters.h"

#include "common/default_text.h"
#include "common/errors.h"

#include <sstream>

namespace torshear::dem
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;

  namespace
  {
    void declare_timing(dealii::ParameterHandler &prm, const StageTiming &d,
                        const std::string &what)
    {
      prm.declare_entry("min time", default_text(d.min_time),
                        Double(0.0, 100.0),
                        "Simulated time of " + what +
                          " before the rest test is applied [s]. Range "
                          "[0, 100].");
      prm.declare_entry("max time", default_text(d.max_time),
                        Double(1.0e-6, 100.0),
                        "Simulated time after which " + what +
                          " ends even if not at rest (reported) [s]. Range "
                          "[1e-6, 100].");
    }
    std::string number(const double v)
    {
      std::ostringstream s;
      s.precision(6);
      s << v;
      return s.str();
    }

    void check_timing(const StageTiming &t, const std::string &path)
    {
      if (t.min_time > t.max_time)
        throw InputError(out_of_range_message(path + "/min time",
                                              number(t.min_time), "s",
                                              "[0, max time] = [0, " +
                                                number(t.max_time) + "]"));
    }

    StageTiming parse_timing(dealii::ParameterHandler &prm)
    {
      return {prm.get_double("min time"), prm.get_double("max time")};
    }
  } // namespace

  namespace
  {
    void declare_phase2(dealii::ParameterHandler &prm,
                        const SpecimenParameters &d)
    {
      prm.enter_subsection("phase 2");
      prm.declare_entry(
        "cap", keyword_of(cap_kind_keywords, d.cap_kind),
        Selection(selection_pattern(cap_kind_keywords)),
        "clump: the study's 3 discs x 16 rings; plate: a single "
        "disc of the same rings (lighter); fe: the clump, turned by the "
        "drive through the torsional stiffness of a deal.II elastic solid "
        "of the cap ('fe cap', docs/theory/cap.md) [-].");
      FeCapInputs::declare(prm);
      prm.declare_entry("cap mass", default_text(d.cap_mass),
                        Double(1.0e-6, 1.0e3),
                        "Mass of the actuator; sets the density of the cap "
                        "spheres [kg]. Range [1e-6, 1e3].");
      prm.declare_entry("cap sphere diameter",
                        default_text(d.cap_sphere_diameter),
                        Double(1.0e-5, 0.01), "[m]. Range [1e-5, 0.01].");
      prm.declare_entry("cap outer radius", default_text(d.cap_outer_radius),
                        Double(1.0e-4, 1.0),
                        "Centre radius of the outermost ring [m]. Range "
                        "[1e-4, 1].");
      prm.declare_entry(
        "cap inner radius", default_text(d.cap_inner_radius), Double(0.0, 1.0),
        "Centre radius of the innermost ring [m]. Range [0, 1].");
      prm.declare_entry("cap rings", default_text(d.cap_rings),
                        Integer(1, 1000),
                        "Rings per disc [-]. Range [1, 1000].");
      prm.declare_entry("cap discs", default_text(d.cap_discs), Integer(1, 100),
                        "Stacked discs of the clump (the plate always has 1) "
                        "[-]. Range [1, 100].");
      prm.declare_entry("cap spacing", default_text(d.cap_spacing),
                        Double(1.0e-5, 0.1),
                        "Centre spacing along each ring, at least the sphere "
                        "diameter [m]. Range [1e-5, 0.1].");
      prm.declare_entry("load ramp time", default_text(d.load_ramp_time),
                        Double(0.0, 10.0),
                        "The axial load rises linearly to p pi R^2 over this "
                        "time [s]. Range [0, 10].");
      prm.declare_entry("band fraction", default_text(d.band_fraction),
                        Double(0.0, 0.5),
                        "Soil centred above (1 - fraction) H is glued to the "
                        "cap, H the height of the cap's bottom [-]. Range "
                        "[0, 0.5].");
      prm.declare_entry("base band fraction",
                        default_text(d.base_band_fraction), Double(0.0, 0.5),
                        "Soil centred below fraction x H is fixed (the base "
                        "stone; carries the torque of the test) [-]. Range "
                        "[0, 0.5].");
      prm.enter_subsection("seating");
      declare_timing(prm, d.seating, "seating the cap under the load");
      prm.leave_subsection();
      prm.enter_subsection("gluing");
      declare_timing(prm, d.gluing, "the glued band settling");
      prm.leave_subsection();
      prm.leave_subsection();
    }

    void declare_phase3(dealii::ParameterHandler &prm,
                        const SpecimenParameters &d)
    {
      prm.enter_subsection("phase 3");
      prm.declare_entry("membrane rings", default_text(d.membrane_rings),
                        Integer(1, 100000), "[-]. Range [1, 1e5].");
      prm.declare_entry("membrane spheres per ring",
                        default_text(d.membrane_per_ring), Integer(3, 100000),
                        "[-]. Range [3, 1e5].");
      prm.declare_entry("membrane sphere diameter",
                        default_text(d.membrane_diameter), Double(1.0e-5, 0.01),
                        "The spheres touch the specimen surface r = R [m]. "
                        "Range [1e-5, 0.01].");
      prm.declare_entry("membrane height", default_text(d.membrane_height),
                        Double(1.0e-3, 10.0), "[m]. Range [1e-3, 10].");
      prm.declare_entry("membrane density", default_text(d.membrane_density),
                        Double(1.0, 1.0e5), "[kg/m^3]. Range [1, 1e5].");
      prm.declare_entry("membrane young modulus",
                        default_text(d.membrane_young_modulus),
                        Double(1.0e5, 1.0e12),
                        "Not given by the study; below the glass value so that "
                        "the light spheres do not set the time step [Pa]. "
                        "Range [1e5, 1e12].");
      prm.declare_entry("tether stiffness", default_text(d.tether_stiffness),
                        Double(0.0, 1.0e9),
                        "k of F = -k (x - x0) [N/m]. Range [0, 1e9].");
      prm.declare_entry("membrane damping ratio",
                        default_text(d.membrane_damping_ratio),
                        Double(0.0, 100.0),
                        "Drag on the membrane spheres, c = ratio x 2 sqrt(k m) "
                        "(the surrounding cell fluid; damps the tether "
                        "oscillation) [-]. Range [0, 100].");
      prm.declare_entry("membrane servo time",
                        default_text(d.membrane_servo_time), Double(0.0, 10.0),
                        "> 0: the inward force (the same on every tethered "
                        "sphere) is servo-controlled so that the soil's "
                        "outward contact force on the membrane equals p x the "
                        "tethered area, relaxing over this time; 0: the "
                        "study's constant p x tributary area, of which the "
                        "spheres that hang between surface grains and the "
                        "tethers keep about a third [s]. Range [0, 10].");
      prm.declare_entry("membrane servo tolerance",
                        default_text(d.membrane_servo_tolerance),
                        Double(1.0e-4, 0.5),
                        "Phase 3 is at rest only when the soil's outward force "
                        "on the membrane is within this fraction of its target "
                        "[-]. Range [1e-4, 0.5].");
      prm.declare_entry("membrane seal",
                        keyword_of(membrane_seal_keywords, d.membrane_seal),
                        Selection(selection_pattern(membrane_seal_keywords)),
                        "Which membrane spheres move with the cap's rigid body "
                        "instead of being tethered: cap = those beside the cap "
                        "(above its lower face, the lab's O-ring; the glued "
                        "band stays confined by the pressure); band = also "
                        "those beside the glued band (no confinement there) "
                        "[-].");
      prm.declare_entry("tether reference",
                        keyword_of(tether_reference_keywords,
                                   d.tether_reference),
                        Selection(selection_pattern(tether_reference_keywords)),
                        "Where each sphere is tethered: wrapped = where it was "
                        "placed on the specimen surface (it then transmits "
                        "the full p x area); cylinder = the generation "
                        "cylinder, as the study (the tether takes k x the "
                        "inward displacement off the pressure) [-].");
      prm.declare_entry(
        "membrane", keyword_of(membrane_kind_keywords, d.membrane),
        Selection(selection_pattern(membrane_kind_keywords)),
        "tethered = the study's membrane spheres tied by springs to points "
        "in space (the entries above); fe = a deal.II latex shell sealed to "
        "base and cap under the cell pressure ('fe membrane'; "
        "docs/theory/membrane.md) [-].");
      FeMembraneInputs::declare(prm);
      prm.enter_subsection("confinement");
      declare_timing(prm, d.confinement, "the confinement by the membrane");
      prm.leave_subsection();
      prm.leave_subsection();
    }
  } // namespace

  void SpecimenParameters::declare(dealii::ParameterHandler &prm)
  {
    const SpecimenParameters d;
    prm.enter_subsection("specimen");
    prm.declare_entry("soil material", d.soil_material,
                      dealii::Patterns::Anything(),
                      "Name of the soil material in dem/materials; the "
                      "inserted particles must be of it [-].");
    prm.declare_entry("confining pressure", default_text(d.confining_pressure),
                      Double(1.0, 1.0e8),
                      "Confining pressure p: axial load p pi R^2 on the cap, "
                      "inward force p x tributary area on every membrane "
                      "sphere [Pa]. Range [1, 1e8].");
    prm.declare_entry("test friction", default_text(d.test_friction),
                      Double(0.0, 2.0),
                      "Soil friction coefficient from phase 2 on (phase 1 "
                      "uses the material's own value, 0 in the study) [-]. "
                      "Range [0, 2].");
    prm.declare_entry("rest speed", default_text(d.rest_speed),
                      Double(1.0e-9, 10.0),
                      "A stage is at rest when the rms speed of the free "
                      "particles is below this [m/s]. Range [1e-9, 10].");
    prm.declare_entry("rest check interval",
                      default_text(d.rest_check_interval), Double(1.0e-6, 10.0),
                      "Simulated time between rest tests [s]. Range "
                      "[1e-6, 10].");

    prm.enter_subsection("phase 1");
    declare_timing(prm, d.deposition, "the deposition");
    prm.leave_subsection();

    declare_phase2(prm, d);

    declare_phase3(prm, d);
    prm.leave_subsection();
  }

  void SpecimenParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("specimen");
    soil_material = prm.get("soil material");
    confining_pressure = prm.get_double("confining pressure");
    test_friction = prm.get_double("test friction");
    rest_speed = prm.get_double("rest speed");
    rest_check_interval = prm.get_double("rest check interval");
    prm.enter_subsection("phase 1");
    deposition = parse_timing(prm);
    prm.leave_subsection();
    prm.enter_subsection("phase 2");
    cap_kind =
      from_keyword(cap_kind_keywords, prm.get("cap"), "specimen/phase 2/cap");
    cap_mass = prm.get_double("cap mass");
    cap_sphere_diameter = prm.get_double("cap sphere diameter");
    cap_outer_radius = prm.get_double("cap outer radius");
    cap_inner_radius = prm.get_double("cap inner radius");
    cap_rings = prm.get_integer("cap rings");
    cap_discs = cap_kind == CapKind::plate ? 1 : prm.get_integer("cap discs");
    fe_cap.parse(prm);
    cap_spacing = prm.get_double("cap spacing");
    load_ramp_time = prm.get_double("load ramp time");
    band_fraction = prm.get_double("band fraction");
    base_band_fraction = prm.get_double("base band fraction");
    prm.enter_subsection("seating");
    seating = parse_timing(prm);
    prm.leave_subsection();
    prm.enter_subsection("gluing");
    gluing = parse_timing(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    prm.enter_subsection("phase 3");
    membrane_rings = prm.get_integer("membrane rings");
    membrane_per_ring = prm.get_integer("membrane spheres per ring");
    membrane_diameter = prm.get_double("membrane sphere diameter");
    membrane_height = prm.get_double("membrane height");
    membrane_density = prm.get_double("membrane density");
    membrane_young_modulus = prm.get_double("membrane young modulus");
    tether_stiffness = prm.get_double("tether stiffness");
    membrane_damping_ratio = prm.get_double("membrane damping ratio");
    tether_reference =
      from_keyword(tether_reference_keywords, prm.get("tether reference"),
                   "specimen/phase 3/tether reference");
    membrane_seal =
      from_keyword(membrane_seal_keywords, prm.get("membrane seal"),
                   "specimen/phase 3/membrane seal");
    membrane_servo_time = prm.get_double("membrane servo time");
    membrane_servo_tolerance = prm.get_double("membrane servo tolerance");
    membrane = from_keyword(membrane_kind_keywords, prm.get("membrane"),
                            "specimen/phase 3/membrane");
    fe_membrane.parse(prm);
    prm.enter_subsection("confinement");
    confinement = parse_timing(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    prm.leave_subsection();
    validate();
  }

  void SpecimenParameters::validate() const
  {
    if (cap_inner_radius > cap_outer_radius)
      throw InputError(out_of_range_message("specimen/phase 2/cap inner radius",
                                            number(cap_inner_radius), "m",
                                            "[0, cap outer radius] = [0, " +
                                              number(cap_outer_radius) + "]"));
    if (cap_spacing < cap_sphere_diameter)
      throw InputError(
        out_of_range_message("specimen/phase 2/cap spacing",
                             number(cap_spacing), "m",
                             "[cap sphere diameter, 0.1] = [" +
                               number(cap_sphere_diameter) + ", 0.1]",
                             "neighbouring cap spheres would overlap."));
    if (band_fraction + base_band_fraction >= 0.9)
      throw InputError(
        out_of_range_message("specimen/phase 2/band fraction",
                             number(band_fraction), "-",
                             "[0, 0.9 - base band fraction] = [0, " +
                               number(0.9 - base_band_fraction) + "]"));
    if (base_band_fraction <= 0.0)
      throw InputError(out_of_range_message(
        "specimen/phase 2/base band fraction", number(base_band_fraction), "-",
        "(0, 0.5]",
        "the base must carry the torque and the membrane is sealed to it."));
    check_timing(deposition, "specimen/phase 1");
    check_timing(seating, "specimen/phase 2/seating");
    check_timing(gluing, "specimen/phase 2/gluing");
    check_timing(confinement, "specimen/phase 3/confinement");
    if (seating.min_time < load_ramp_time)
      throw InputError(out_of_range_message(
        "specimen/phase 2/seating/min time", number(seating.min_time), "s",
        "[load ramp time, max time] = [" + number(load_ramp_time) + ", " +
          number(seating.max_time) + "]",
        "the cap cannot be at rest before the load is complete."));
  }
} // namespace torshear::dem
