#include "dem/specimen/torsion_test_parameters.h"

#include "common/default_text.h"
#include "common/errors.h"

#include <deal.II/base/utilities.h>

#include <sstream>

namespace torshear::dem
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  namespace
  {
    void declare_schedule(dealii::ParameterHandler &prm,
                          const TorsionTestParameters &defaults)
    {
      prm.declare_entry("amplitudes", default_text(defaults.amplitudes_percent),
                        List(Double(1e-7, 10.0), 1, 100),
                        "Single shear strain amplitudes at r = 0.8 R, in "
                        "increasing order [%]. Each in [1e-7, 10].");
      prm.declare_entry("cycles", default_text(defaults.cycles),
                        Integer(1, 100),
                        "Cycles per amplitude; the study analysed the first "
                        "two [-]. Range [1, 100].");
      prm.declare_entry("settle time", default_text(defaults.settle_time),
                        Double(0.0, 10.0),
                        "The cap is held still this long before the first "
                        "amplitude: the confined specimen still relaxes (on "
                        "the G1 specimen its strips turned by up to 4e-5 rad, "
                        "eight times the top twist of 1e-4 %, within 15 ms "
                        "of the end of confinement, and then stopped) [s]. "
                        "Range [0, 10].");
      prm.declare_entry("conditioning cycles",
                        default_text(defaults.conditioning_cycles),
                        Integer(0, 100),
                        "Cycles at the first amplitude, after the settle time "
                        "and before the analysed ones, that are run but not "
                        "analysed (the seating cycles of lab practice): they "
                        "shake down what is left of the relaxation after the "
                        "confinement. 0: the first analysed cycle is the "
                        "first one, as in the study [-]. Range [0, 100].");
      prm.declare_entry("rest max time", default_text(defaults.rest_max_time),
                        Double(0.0, 10.0),
                        "Longest rest stage before the test: the cap held "
                        "still, the confinement on, until the specimen is at "
                        "rest (see 'rest drift tolerance') or this time has "
                        "passed; the test then starts from the rested state "
                        "(rest.h5; the settle time still follows). A specimen "
                        "whose seating ended at its max time still creeps: "
                        "on the G2 specimen its strips turned by 1e-5 rad, "
                        "twice the top twist of 1e-4 %, over the first "
                        "amplitude. 0: no rest stage [s]. Range [0, 10].");
      prm.declare_entry("rest drift tolerance",
                        default_text(defaults.rest_drift_tolerance),
                        Double(1e-6, 1e3),
                        "The rest ends when no strip of the twist profile "
                        "turned by more than this fraction of the first "
                        "amplitude's top twist over one of its periods "
                        "(checked every period) [-]. Range [1e-6, 1000].");
      prm.declare_entry("loading",
                        keyword_of(loading_rule_keywords, defaults.loading),
                        Selection(selection_pattern(loading_rule_keywords)),
                        "quasi-static: period = period factor x the shear-wave "
                        "transit time H / sqrt(G/rho) with G from the "
                        "hyperbolic guess; study rate: theta0 sin(0.5 pi t / "
                        "t0), t0 = theta0 / (2 pi f) (period 4 t0) [-].");
      prm.declare_entry("period factor", default_text(defaults.period_factor),
                        Double(1.0, 1e4),
                        "Loading period over the transit time [-]. Range "
                        "[1, 1e4].");
      prm.declare_entry("G0 estimate", default_text(defaults.g0_estimate),
                        Double(1e5, 1e11),
                        "Small-strain G for the transit time [Pa]. Range "
                        "[1e5, 1e11].");
      prm.declare_entry("reference strain",
                        default_text(defaults.reference_strain_percent),
                        Double(1e-6, 10.0),
                        "gamma_r of the guess G = G0 / (1 + gamma / gamma_r) "
                        "used only for the period [%]. Range [1e-6, 10].");
      prm.declare_entry("study frequency",
                        default_text(defaults.study_frequency),
                        Double(1e-4, 100.0),
                        "f of the study's rate law [Hz]. Range [1e-4, 100].");
      prm.declare_entry("representative radius",
                        default_text(defaults.representative_radius),
                        Double(0.1, 1.0),
                        "r / R at which gamma = theta r / H and tau = r T / "
                        "J_p (the same radius, so that tau / gamma is G of an "
                        "elastic specimen) [-]. Range [0.1, 1].");
    }

    void declare_measurements(dealii::ParameterHandler &prm,
                              const TorsionTestParameters &defaults)
    {
      prm.declare_entry(
        "record interval", default_text(defaults.record_interval),
        Double(1e-8, 1.0),
        "Time between rows of series.csv [s]. Range [1e-8, 1].");
      prm.declare_entry(
        "torque samples per record", default_text(defaults.torque_samples),
        Integer(1, 10000),
        "Each row also holds the mean of twist and band torques "
        "over this many evenly spaced samples of the interval "
        "before it (the analysis uses the means: they filter "
        "the contact vibrations that instant samples alias) "
        "[-]. Range [1, 10000].");
      prm.declare_entry("loop harmonics", default_text(defaults.loop_harmonics),
                        Integer(0, 50),
                        "G and D of each cycle from its periodic fit with this "
                        "many harmonics (drift and noise above them removed; "
                        "docs/theory/hysteresis_analysis.md); 0: from the raw "
                        "samples [-]. Range [0, 50].");
      prm.declare_entry("continuum pressure exponent",
                        default_text(defaults.continuum_pressure_exponent),
                        Double(0.0, 1.0),
                        "n of G0 = G_ref (p / p_ref)^n in the continuum "
                        "reference run alongside (its G_ref is the DEM's "
                        "small-strain G) [-]. Range [0, 1].");
      prm.declare_entry("continuum refinements",
                        default_text(defaults.continuum_refinements),
                        Integer(1, 7),
                        "Global refinements of the continuum reference's mesh "
                        "[-]. Range [1, 7].");
      prm.declare_entry("profile strips", default_text(defaults.profile_strips),
                        Integer(2, 100),
                        "Strips of the twist profile along the height [-]. "
                        "Range [2, 100].");
      prm.declare_entry("strip membership",
                        keyword_of(strip_membership_keywords,
                                   defaults.strip_membership),
                        Selection(selection_pattern(strip_membership_keywords)),
                        "Which grains make a strip of the twist profile (and "
                        "of the rest's criterion): start, those whose centre "
                        "was in it at the start of the test (Lagrangian: a "
                        "grain crossing a strip boundary does not move the "
                        "strips' twists); current, those in it now (before "
                        "this entry the only one; on the G2 rest the glued "
                        "band's strip jumped by 1e-5 rad as grains crossed "
                        "into it) [-].");
      prm.declare_entry("strip outlier cut",
                        default_text(defaults.strip_outlier_cut),
                        Double(0.0, 100.0),
                        "The grains of a strip of the twist profile (and of "
                        "the rest's criterion) whose angle is further than "
                        "this many scaled median absolute deviations (1.4826 "
                        "MAD) from the strip's median angle are left out of "
                        "its twist: rattlers, fines loose in the voids that "
                        "wander by millimetres while the skeleton turns by "
                        "micro-radians. With a cut the twists of every grain "
                        "are written beside, in strip_twist_all.csv. 0: every "
                        "grain (then the rattlers' creep dominates the "
                        "profile at 1e-4 % and the settle check) [-]. Range 0 "
                        "or [2, 100] (below 2 a normal strip loses a "
                        "twentieth of its grains).");
      prm.declare_entry(
        "membrane tangential drag",
        default_text(defaults.membrane_tangential_drag),
        dealii::Patterns::Bool(),
        "During the test, whether the drag of the membrane "
        "spheres (specimen/membrane damping ratio, there to damp "
        "the tether oscillation) also acts about the axis: "
        "true, it is a viscous anchor of the twisting soil to "
        "the ground (at a period of 5 ms it added about 5 "
        "points of D); false, radial and vertical only [-].");
    }
  } // namespace

  void TorsionTestParameters::declare(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("torsional test");
    const TorsionTestParameters defaults; // the typed options' one source
    declare_schedule(prm, defaults);
    declare_measurements(prm, defaults);
    prm.declare_entry("specimen from", default_text(defaults.specimen_from),
                      dealii::Patterns::Anything(),
                      "Empty: the specimen is built in (or taken from) this "
                      "case's output directory; else the output directory of "
                      "another case whose specimen to twist (its phase3.h5; "
                      "the specimen subsection must be the same) [-].");
    prm.declare_entry("lab data", default_text(defaults.lab_data),
                      dealii::Patterns::Anything(),
                      "Lab tests CSV, relative to the .prm file [-].");
    prm.declare_entry("lab test", default_text(defaults.lab_test),
                      dealii::Patterns::Anything(),
                      "Lab test to compare with [-].");
    prm.declare_entry("lab frequency", default_text(defaults.lab_frequency),
                      Double(0.0, 100.0),
                      "Frequency of the lab curve [Hz]. Range [0, 100].");
    prm.leave_subsection();
  }

  void TorsionTestParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("torsional test");
    amplitudes_percent.clear();
    for (const auto &a :
         dealii::Utilities::split_string_list(prm.get("amplitudes"), ','))
      amplitudes_percent.push_back(dealii::Utilities::string_to_double(a));
    cycles = prm.get_integer("cycles");
    settle_time = prm.get_double("settle time");
    conditioning_cycles = prm.get_integer("conditioning cycles");
    rest_max_time = prm.get_double("rest max time");
    rest_drift_tolerance = prm.get_double("rest drift tolerance");
    loading = from_keyword(loading_rule_keywords, prm.get("loading"),
                           "torsional test/loading");
    period_factor = prm.get_double("period factor");
    g0_estimate = prm.get_double("G0 estimate");
    reference_strain_percent = prm.get_double("reference strain");
    study_frequency = prm.get_double("study frequency");
    representative_radius = prm.get_double("representative radius");
    record_interval = prm.get_double("record interval");
    torque_samples = prm.get_integer("torque samples per record");
    loop_harmonics = prm.get_integer("loop harmonics");
    specimen_from = prm.get("specimen from");
    membrane_tangential_drag = prm.get_bool("membrane tangential drag");
    continuum_pressure_exponent = prm.get_double("continuum pressure exponent");
    continuum_refinements = prm.get_integer("continuum refinements");
    profile_strips = prm.get_integer("profile strips");
    strip_membership =
      from_keyword(strip_membership_keywords, prm.get("strip membership"),
                   "torsional test/strip membership");
    strip_outlier_cut = prm.get_double("strip outlier cut");
    lab_data = prm.get("lab data");
    lab_test = prm.get("lab test");
    lab_frequency = prm.get_double("lab frequency");
    prm.leave_subsection();
    validate();
  }

  void TorsionTestParameters::validate() const
  {
    const auto number = [](const double v) {
      std::ostringstream s;
      s << v;
      return s.str();
    };
    for (std::size_t k = 1; k < amplitudes_percent.size(); ++k)
      if (amplitudes_percent[k] <= amplitudes_percent[k - 1])
        {
          std::string list;
          for (const double a : amplitudes_percent)
            list += (list.empty() ? "" : ", ") + number(a);
          throw InputError("'torsional test/amplitudes' = " + list +
                           " is not in increasing order.");
        }
    if (strip_outlier_cut > 0.0 && strip_outlier_cut < 2.0)
      throw InputError(
        "'torsional test/strip outlier cut' = " + number(strip_outlier_cut) +
        ": allowed 0 (every grain) or [2, 100] scaled median "
        "absolute deviations.");
  }
} // namespace torshear::dem
