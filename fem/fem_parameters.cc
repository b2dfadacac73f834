#include "fem/fem_parameters.h"

#include "common/default_text.h"
#include "common/errors.h"
#include "fem/fem_errors.h"

#include <deal.II/base/utilities.h>

#include <cmath>
#include <sstream>

namespace torshear::fem
{
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  namespace internal
  {
    std::string str(const double v)
    {
      std::ostringstream s;
      s << v;
      return s.str();
    }
    std::vector<double> doubles(const std::string &text)
    {
      std::vector<double> v;
      for (const auto &s : dealii::Utilities::split_string_list(text, ','))
        v.push_back(dealii::Utilities::string_to_double(s));
      return v;
    }
  } // namespace internal

  namespace
  {
    void declare_material(dealii::ParameterHandler &prm)
    {
      const FemParameters d;
      prm.enter_subsection("material");
      prm.declare_entry("law",
                        keyword_of(ShearStressLaw::keywords,
                                   FemParameters().law),
                        Selection(selection_pattern(ShearStressLaw::keywords)),
                        "Shear stress-strain law [-]: elastic, or a hyperbolic "
                        "backbone (Hardin-Drnevich, Darendeli) with Masing "
                        "unloading and reloading.");
      prm.declare_entry("shear modulus", default_text(d.shear_modulus),
                        Double(1.0, 1e13),
                        "Small-strain shear modulus G_ref at p_ref [Pa]. Range "
                        "[1, 1e13].");
      prm.declare_entry("reference pressure",
                        default_text(d.reference_pressure), Double(1.0, 1e10),
                        "p_ref of G0 = G_ref (p'/p_ref)^n [Pa].");
      prm.declare_entry("pressure exponent", default_text(d.pressure_exponent),
                        Double(0.0, 1.0),
                        "n of G0 = G_ref (p'/p_ref)^n [-]: 0.5 sand-like, 1/3 "
                        "Hertzian. Range [0, 1].");
      prm.declare_entry("confining pressure",
                        default_text(d.confining_pressure), Double(0.0, 1e10),
                        "Mean effective stress at the top, p_c [Pa]. Range "
                        "[0, 1e10].");
      prm.declare_entry("unit weight", default_text(d.unit_weight),
                        Double(0.0, 1e6),
                        "Effective unit weight gamma_d for the self-weight "
                        "gradient [N/m^3]; 0: none. Range [0, 1e6].");
      prm.declare_entry("earth pressure coefficient",
                        default_text(d.earth_pressure_coefficient),
                        Double(0.0, 3.0),
                        "K0: p'(z) = p_c + gamma_d (1 + 2 K0)/3 (H - z) [-]. "
                        "Range [0, 3].");
      prm.declare_entry("reference strain", default_text(d.reference_strain),
                        Double(1e-9, 1.0),
                        "gamma_r of the hyperbolic backbone [-] (not %). Range "
                        "[1e-9, 1].");
      prm.declare_entry("curvature", default_text(d.curvature),
                        Double(0.3, 2.0),
                        "a of the Darendeli backbone [-]. Range [0.3, 2].");
      prm.leave_subsection();
    }
  } // namespace

  void FemParameters::declare(dealii::ParameterHandler &prm)
  {
    const FemParameters d;
    prm.enter_subsection("continuum");
    prm.enter_subsection("geometry");
    prm.declare_entry("radius", default_text(d.radius), Double(1e-4, 10.0),
                      "Outer radius R [m]. Range [1e-4, 10].");
    prm.declare_entry("inner radius", default_text(d.inner_radius),
                      Double(0.0, 10.0),
                      "Inner radius R_i [m]; 0 for the solid specimen. Range "
                      "[0, R).");
    prm.declare_entry("height", default_text(d.height), Double(1e-4, 100.0),
                      "Height H [m]. Range [1e-4, 100].");
    prm.declare_entry("rigid band height", default_text(d.band_height),
                      Double(0.0, 100.0),
                      "Height of the rigid top band (the glued layer) [m]; 0: "
                      "only the top face is rigid. Range [0, H).");
    prm.declare_entry("degree", default_text(d.degree), Integer(1, 4),
                      "Lagrange element degree [-]. Range [1, 4].");
    prm.declare_entry("refinements", default_text(d.refinements), Integer(0, 9),
                      "Global refinements of the 1 x 4 coarse mesh [-]. Range "
                      "[0, 9].");
    prm.leave_subsection();

    declare_material(prm);

    prm.enter_subsection("loading");
    prm.declare_entry("control",
                      keyword_of(torsion_control_keywords,
                                 FemParameters().control),
                      Selection(selection_pattern(torsion_control_keywords)),
                      "Prescribed top twist or applied top torque [-].");
    prm.declare_entry("amplitudes", default_text(d.amplitudes),
                      List(Double(0.0, 1e9), 1, 100),
                      "Amplitudes, twist [rad] or torque [N m], applied in "
                      "order.");
    prm.declare_entry("cycles", default_text(d.cycles), Integer(0, 1000),
                      "Analysed sinusoidal cycles per amplitude, after one "
                      "lead-in cycle; 0: one monotonic ramp [-]. Range "
                      "[0, 1000].");
    prm.declare_entry("steps per cycle", default_text(d.steps_per_cycle),
                      Integer(8, 100000),
                      "Quasi-static load steps per cycle (or per ramp) [-]. "
                      "Range [8, 1e5].");
    prm.declare_entry("representative radius",
                      default_text(d.representative_radius), Double(0.0, 1.0),
                      "r/R at which the lab defines gamma = theta r / H and "
                      "tau = r T / J [-]. Range (0, 1].");
    prm.leave_subsection();

    prm.enter_subsection("solver");
    prm.declare_entry("newton tolerance", default_text(d.newton_tolerance),
                      Double(1e-15, 1e-2),
                      "Newton stops when the residual fell by this factor "
                      "[-]. Range [1e-15, 1e-2].");
    prm.declare_entry("newton iterations",
                      default_text(d.newton_max_iterations), Integer(1, 1000),
                      "Maximum Newton iterations per load step [-].");
    prm.leave_subsection();

    prm.enter_subsection("output");
    prm.declare_entry("directory", default_text(d.output_directory),
                      dealii::Patterns::Anything(), "Output directory [-].");
    prm.declare_entry("profile heights", default_text(d.profile_heights),
                      List(Double(0.0, 1.0), 1, 20),
                      "z/H of the tau(r) and cumulative torque T(r) profiles "
                      "[-].");
    prm.declare_entry("write vtu", default_text(d.write_vtu), Bool(),
                      "Write .vtu/.pvtu/.pvd fields at every amplitude peak "
                      "[-].");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void FemParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("continuum");
    prm.enter_subsection("geometry");
    radius = prm.get_double("radius");
    inner_radius = prm.get_double("inner radius");
    height = prm.get_double("height");
    band_height = prm.get_double("rigid band height");
    degree = static_cast<unsigned int>(prm.get_integer("degree"));
    refinements = static_cast<unsigned int>(prm.get_integer("refinements"));
    prm.leave_subsection();
    prm.enter_subsection("material");
    law = from_keyword(ShearStressLaw::keywords, prm.get("law"),
                       "continuum/material/law");
    shear_modulus = prm.get_double("shear modulus");
    reference_pressure = prm.get_double("reference pressure");
    pressure_exponent = prm.get_double("pressure exponent");
    confining_pressure = prm.get_double("confining pressure");
    unit_weight = prm.get_double("unit weight");
    earth_pressure_coefficient = prm.get_double("earth pressure coefficient");
    reference_strain = prm.get_double("reference strain");
    curvature = prm.get_double("curvature");
    prm.leave_subsection();
    prm.enter_subsection("loading");
    control = from_keyword(torsion_control_keywords, prm.get("control"),
                           "continuum/loading/control");
    amplitudes = internal::doubles(prm.get("amplitudes"));
    cycles = static_cast<unsigned int>(prm.get_integer("cycles"));
    steps_per_cycle =
      static_cast<unsigned int>(prm.get_integer("steps per cycle"));
    representative_radius = prm.get_double("representative radius");
    prm.leave_subsection();
    prm.enter_subsection("solver");
    newton_tolerance = prm.get_double("newton tolerance");
    newton_max_iterations =
      static_cast<unsigned int>(prm.get_integer("newton iterations"));
    prm.leave_subsection();
    prm.enter_subsection("output");
    output_directory = prm.get("directory");
    profile_heights = internal::doubles(prm.get("profile heights"));
    write_vtu = prm.get_bool("write vtu");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  double FemParameters::polar_moment() const
  {
    return 0.5 * M_PI * (std::pow(radius, 4) - std::pow(inner_radius, 4));
  }

  void FemParameters::validate() const
  {
    using internal::str;
    if (inner_radius >= radius)
      throw InputError(
        "'continuum/geometry/inner radius' = " + str(inner_radius) +
        " [m] is outside the allowed range [0, R) = [0, " + str(radius) + ").");
    if (band_height >= height)
      throw InputError(
        "'continuum/geometry/rigid band height' = " + str(band_height) +
        " [m] is outside the allowed range [0, H) = [0, " + str(height) +
        "): the band cannot be taller than "
        "the specimen.");
    if (representative_radius <= 0.0)
      throw InputError("'continuum/loading/representative radius' = 0 [-] "
                       "is outside the allowed range (0, 1].");
    if (pressure_exponent > 0.0 && confining_pressure <= 0.0 &&
        unit_weight <= 0.0)
      throw InputError("'continuum/material/confining pressure' = 0 [Pa] "
                       "with 'pressure exponent' > 0 gives G0 = 0; allowed "
                       "range (0, 1e10] (or a positive unit weight).");
    if (control == TorsionControl::torque &&
        law != ShearStressLaw::Kind::elastic)
      {
        // largest torque the hyperbolic law can carry: tau_max = G0 gamma_r
        // everywhere (G0 at the top, where p' is smallest)
        const double p_top = confining_pressure;
        const double g0 =
          shear_modulus * std::pow(std::max(p_top, 1e-300) / reference_pressure,
                                   pressure_exponent);
        const double tau_max = g0 * reference_strain;
        const double t_max = 2.0 * M_PI / 3.0 * tau_max *
                             (std::pow(radius, 3) - std::pow(inner_radius, 3));
        for (const double a : amplitudes)
          if (a >= t_max)
            throw InputError(
              "'continuum/loading/amplitudes' = " + str(a) +
              " [N m] is outside the allowed range (0, " + str(t_max) +
              "): the hyperbolic law cannot carry more than tau_max = G0 "
              "gamma_r = " +
              str(tau_max) + " Pa over the section.");
      }
  }
} // namespace torshear::fem
