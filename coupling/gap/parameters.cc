#include "coupling/gap/parameters.h"

#include "common/default_text.h"
#include "common/errors.h"
#include "coupling/gap/effects.h"

#include <deal.II/base/utilities.h>

#include <cmath>
#include <sstream>

namespace torshear::gap
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  namespace
  {
    /** A number of a list entry; InputError naming the entry otherwise
     * (std::stod throws for "abc" and for 1e-320 alike). */
    double list_number(const std::string &entry, const std::string &text)
    {
      try
        {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && std::isfinite(v))
            return v;
        }
      catch (const std::exception &)
        {}
      throw InputError("'gap diagnosis/" + entry + "': '" + text +
                       "' is not a finite number.");
    }

    std::string all_effects()
    {
      std::string s;
      for (const auto &n : effect_names())
        s += (s.empty() ? "" : ", ") + n;
      return s;
    }

    /** "ID@FREQUENCY_HZ, ID, ...": the entry text of a list of tests. */
    std::string tests_text(const std::vector<LabTestChoice> &tests)
    {
      std::string s;
      for (const auto &t : tests)
        s += (s.empty() ? "" : ", ") + t.id +
             (std::isnan(t.frequency_hz) ? "" :
                                           "@" + default_text(t.frequency_hz));
      return s;
    }

    /** "TEST: CASE, ...": the entry text of the held-out cases. */
    std::string cases_text(const std::map<std::string, std::string> &cases)
    {
      std::string s;
      for (const auto &[test, file] : cases)
        s += (s.empty() ? "" : ", ") + test + ": " + file;
      return s;
    }

    std::vector<LabTestChoice> parse_tests(const std::string &entry,
                                           const std::string &text)
    {
      std::vector<LabTestChoice> out;
      for (const auto &item : dealii::Utilities::split_string_list(text, ','))
        {
          const auto at = item.find('@');
          LabTestChoice c{item.substr(0, at), NAN};
          if (at != std::string::npos)
            {
              try
                {
                  c.frequency_hz = std::stod(item.substr(at + 1));
                }
              catch (...)
                {
                  throw InputError("'gap diagnosis/" + entry + "': '" + item +
                                   "' is not ID or ID@FREQUENCY_HZ.");
                }
            }
          out.push_back(c);
        }
      return out;
    }
  } // namespace

  std::string LabTestChoice::label() const
  {
    std::ostringstream s;
    s << id;
    if (!std::isnan(frequency_hz))
      s << " at " << frequency_hz << " Hz";
    return s.str();
  }

  namespace
  {
    void declare_inputs(dealii::ParameterHandler &prm)
    {
      const GapParameters defaults;
      prm.declare_entry(
        "screening case", default_text(defaults.screening_case), Anything(),
        "Torsional test case of the cheap screening model (same "
        "material and law, a smaller specimen), relative to this "
        "file [-].");
      prm.declare_entry(
        "full case", default_text(defaults.full_case), Anything(),
        "Torsional test case of the full specimen: the baseline "
        "model of the lab comparison; run if it has not been "
        "[-].");
      prm.declare_entry("lab data", default_text(defaults.lab_data), Anything(),
                        "Laboratory table, relative to this file [-].");
      prm.declare_entry("fit tests", tests_text(defaults.fit_tests),
                        List(Anything(), 1),
                        "Lab tests the effects are fitted on: ID or "
                        "ID@FREQUENCY_HZ (ID alone: every frequency) [-].");
      prm.declare_entry("held-out tests", tests_text(defaults.heldout_tests),
                        List(Anything()),
                        "Lab tests never used in a fit: the gap on them before "
                        "and after the attributed effects [-].");
      prm.declare_entry("noise tests", default_text(defaults.noise_tests),
                        List(Anything(), 1),
                        "Tests whose spread between frequencies and replicates "
                        "is the lab's noise floor [-].");
      prm.declare_entry("held-out cases", cases_text(defaults.heldout_cases),
                        Anything(),
                        "TEST: CASE pairs (comma separated): the full-specimen "
                        "baseline of a held-out test of another material; a "
                        "case not run yet is reported as such [-].");
      prm.declare_entry("candidates", all_effects(), List(Anything(), 1),
                        "Candidate effects (docs/theory/gap_diagnosis.md): " +
                          all_effects() + " [-].");
      prm.declare_entry("screening seeds",
                        default_text(defaults.screening_seeds),
                        List(Integer(0), 1, 16),
                        "Packings of the screening specimen: the first entry "
                        "stands for the screening case's own (its value is not "
                        "used), each further one is an insertion seed whose "
                        "specimen is built to measure the DEM's seed-to-seed "
                        "spread [-].");
    }

    void declare_twin_entries(dealii::ParameterHandler &prm,
                              const GapParameters &defaults)
    {
      prm.declare_entry(
        "twins", default_text(defaults.twins), Bool(),
        "Twin experiments: every candidate planted in turn, plus "
        "a null twin [-].");
      prm.declare_entry("twin planted fraction",
                        default_text(defaults.twin_planted_fraction),
                        Double(0.05, 1.0),
                        "How far each effect is planted: this fraction of the "
                        "way from where 'twin planted from' counts (off the "
                        "computed grid; not told to the diagnosis). Range "
                        "[0.05, 1] [-].");
      prm.declare_entry("twin planted from",
                        keyword_of(planted_from_keywords,
                                   defaults.twin_planted_from),
                        Selection(selection_pattern(planted_from_keywords)),
                        "baseline: planted value = b + fraction (far - b), far "
                        "the range end farther from the baseline b (every "
                        "effect moved by the same share of what its range "
                        "allows); range low: low + fraction (high - low), "
                        "which plants an effect whose baseline sits inside "
                        "its range (strain radius, contact stiffness) weaker "
                        "or stronger than the others [-].");
      prm.declare_entry("twin held-out amplitudes",
                        default_text(defaults.twin_heldout_amplitudes),
                        List(Double(1e-8, 10.0), 1),
                        "Amplitudes [%] of the twins not used in their fit: "
                        "where the recovered fraction of the planted gap is "
                        "measured [-].");
      prm.declare_entry("twin confinements",
                        default_text(defaults.twin_confinements_kpa),
                        List(Double(1.0, 1.0e5), 0, 4),
                        "Other confining pressures [kPa] at which the twins' "
                        "data are also made: the screening specimen built and "
                        "confined at each, every candidate's responses and "
                        "every planted truth run there, and each twin fitted "
                        "on all confinements at once (one value per effect; "
                        "apparatus compliance keeps the spring of the "
                        "screening case's own confinement). Empty: the "
                        "screening case's confinement alone, as the lab data "
                        "of the fit. Each must differ from it; range [1, "
                        "1e5] kPa, at most 4 [-].");
      prm.declare_entry(
        "twin confinement floor",
        keyword_of(confinement_floor_keywords, defaults.twin_confinement_floor),
        Selection(selection_pattern(confinement_floor_keywords)),
        "What a twin's emulated (DEM-level) fit divides by at "
        "each of the 'twin confinements': own, the lab's "
        "spread and that confinement's own leave-one-out "
        "emulation error (with 'twin model noise = emulation "
        "error'); first, the screening case's confinement's "
        "floor at every confinement [-].");
      prm.declare_entry("twin noise seed",
                        default_text(defaults.twin_noise_seed), Integer(0),
                        "Seed of the noise drawn on the twins' truths [-].");
      prm.declare_entry("twin model noise",
                        keyword_of(twin_model_noise_keywords,
                                   defaults.twin_model_noise),
                        Selection(selection_pattern(twin_model_noise_keywords)),
                        "The model's part of the twins' noise floor (the fits' "
                        "divisor; drawn on the truth too only with 'twin drawn "
                        "noise = twin floor'), added to the lab's "
                        "spread in quadrature. emulation error: the response "
                        "library's leave-one-out error on its own DEM runs "
                        "(what parts a twin's truth, a separate run, from its "
                        "emulation; docs/theory/gap_diagnosis.md section 8); "
                        "model scatter: the screening model's cycle-to-cycle "
                        "scatter and the spread of its packings, the floor of "
                        "the real data's kind [-].");
      prm.declare_entry(
        "twin drawn noise",
        keyword_of(twin_drawn_noise_keywords, defaults.twin_drawn_noise),
        Selection(selection_pattern(twin_drawn_noise_keywords)),
        "The noise drawn on a twin's truth, and the floor its "
        "baseline's gap is tested against. lab spread: the "
        "lab's replicate and frequency spread alone (a twin's "
        "truth is a separate DEM run, so it already differs "
        "from its emulation by the model's own error, which the "
        "fits divide by through 'twin model noise'; the "
        "baseline is a computed run of the truth's packing); "
        "twin floor: the whole twins' floor, lab and model "
        "parts, for both (the earlier design, which draws the "
        "model part a second time) [-].");
    }

    void declare_fit_entries(dealii::ParameterHandler &prm,
                             const GapParameters &defaults)
    {
      prm.declare_entry(
        "fit noise", keyword_of(fit_noise_keywords, defaults.fit_noise),
        Selection(selection_pattern(fit_noise_keywords)),
        "What the fits on the real data divide by. by level: a "
        "fit with a DEM-level effect, emulated from the "
        "screening runs, divides by the noise floor with the "
        "screening library's leave-one-out emulation error "
        "added in quadrature; a fit by measurement-level effects "
        "alone (the full run through the measurement chain) by "
        "the floor; fits ranked by -2 ln L on the points every "
        "fit covers, a fit significant when its -2 ln L is "
        "3.84 below its start's (the likelihood ratio). one "
        "floor: every fit divides by the floor, "
        "ranked by chi2; the floor's DEM part (packings and "
        "cycles) already holds the run-to-run scatter that the "
        "emulation error also measures [-].");
      prm.declare_entry(
        "twin fit noise",
        keyword_of(twin_fit_noise_keywords, defaults.twin_fit_noise),
        Selection(selection_pattern(twin_fit_noise_keywords)),
        "What a twin's fits divide by. twin floor: every fit "
        "divides by the twins' floor (lab and model parts) and "
        "the fits are ranked by chi2; by level: a fit whose "
        "effects are all measurement-level predicts with the "
        "truth's own baseline run through the measurement "
        "chain, exact on the library, and divides by the noise "
        "drawn ('twin drawn noise'), a fit with a DEM-level "
        "effect by the twins' floor, and the fits are ranked by "
        "-2 ln L (chi2 + sum of ln sigma^2), which compares "
        "floors; a fit is significant when its -2 ln L is 3.84 "
        "below its start's (the baseline, exact: the drawn "
        "noise), the likelihood ratio [-].");
      prm.declare_entry(
        "twin noise draws", default_text(defaults.twin_noise_draws),
        Integer(1, 100),
        "Noise realisations per planted case (seeds: noise seed "
        "+ 1000 draw + case); the confusion matrix counts every "
        "draw. Range [1, 100] [-].");
      prm.declare_entry("confirm on full specimen",
                        default_text(defaults.confirm_top), Integer(0, 3),
                        "How many of the attributed effects (greedy order) are "
                        "run on the full specimen to confirm the screening "
                        "answer [-].");
      prm.declare_entry("strain band edges", default_text(defaults.band_edges),
                        List(Double(1.0e-8, 10.0), 1, 8),
                        "Edges between strain bands [%], increasing [-].");
      prm.declare_entry(
        "effect settle time", default_text(defaults.effect_settle_time),
        Double(0.0, 10.0),
        "Time at rest before the first amplitude of a run whose "
        "contact law or loading differs from its case's (at "
        "least the case's own 'settle time'): the confined "
        "specimen re-equilibrates with the changed law [s]. "
        "Range [0, 10].");
      prm.declare_entry("response unsteadiness limit",
                        default_text(defaults.unsteadiness_limit), Double(0.0),
                        "Quality gate on effect runs: an amplitude whose "
                        "torque, over the analysed cycles, departs from a "
                        "steady periodic loop (least-squares offset, drift and "
                        "7 harmonics) by an RMS above this fraction of the "
                        "fundamental's amplitude is dropped from the response "
                        "library (the packing rearranged; the emulator "
                        "brackets the value with its neighbours) and listed "
                        "in the report [-]. Range [0, inf); a large value "
                        "turns the gate off.");
      prm.declare_entry("parallel runs", default_text(defaults.parallel_runs),
                        Integer(1, 64),
                        "How many DEM runs of the diagnosis are made at the "
                        "same time, each as its own process with one thread "
                        "(the baselines if missing, the screening responses, "
                        "the twins' truths and other packings; the "
                        "confirmation on the full specimen after them runs "
                        "alone with the case's threads). A run's numbers do "
                        "not depend on its thread count ('dem/simulation/force "
                        "partitions'), so this changes the time taken, not "
                        "the answer. 1: every run one after the other with "
                        "the case's threads [-]. "
                        "Range [1, 64].");
    }
  } // namespace

  void GapParameters::declare(dealii::ParameterHandler &prm)
  {
    const GapParameters defaults; // the typed options' one source
    prm.enter_subsection("gap diagnosis");
    declare_inputs(prm);
    declare_twin_entries(prm, defaults);
    declare_fit_entries(prm, defaults);
    prm.declare_entry("output directory",
                      default_text(defaults.output_directory), Anything(),
                      "Where the report, tables and runs are written [-].");
    for (const auto &n : effect_names())
      {
        prm.enter_subsection(n);
        prm.declare_entry("range", "", List(Double(), 0, 2),
                          "LOW, HIGH of the effect's parameter (unit: the "
                          "catalogue's); empty: the catalogue's range [-].");
        prm.declare_entry("grid points",
                          default_text(EffectRange().grid_points),
                          Integer(0, 20),
                          "Runs over the range for a DEM-level effect (0: the "
                          "catalogue's; measurement effects are exact) [-].");
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void GapParameters::parse(dealii::ParameterHandler &prm)
  {
    const auto list = [](const std::string &s) {
      return dealii::Utilities::split_string_list(s, ',');
    };
    prm.enter_subsection("gap diagnosis");
    screening_case = prm.get("screening case");
    full_case = prm.get("full case");
    lab_data = prm.get("lab data");
    fit_tests = parse_tests("fit tests", prm.get("fit tests"));
    heldout_tests = parse_tests("held-out tests", prm.get("held-out tests"));
    noise_tests = list(prm.get("noise tests"));
    heldout_cases.clear();
    for (const auto &pair : list(prm.get("held-out cases")))
      {
        const auto colon = pair.find(':');
        if (colon == std::string::npos)
          throw InputError("'gap diagnosis/held-out cases': '" + pair +
                           "' is not TEST: CASE.");
        heldout_cases[dealii::Utilities::trim(pair.substr(0, colon))] =
          dealii::Utilities::trim(pair.substr(colon + 1));
      }
    candidates = list(prm.get("candidates"));
    screening_seeds.clear();
    for (const auto &s : list(prm.get("screening seeds")))
      {
        const double v = list_number("screening seeds", s);
        if (v < 0.0 || v > 4294967295.0 || v != std::floor(v))
          throw InputError("'gap diagnosis/screening seeds': '" + s +
                           "' is not an integer in [0, 4294967295].");
        screening_seeds.push_back(static_cast<unsigned long>(v));
      }
    twins = prm.get_bool("twins");
    twin_planted_fraction = prm.get_double("twin planted fraction");
    twin_planted_from =
      from_keyword(planted_from_keywords, prm.get("twin planted from"),
                   "gap diagnosis/twin planted from");
    twin_heldout_amplitudes.clear();
    for (const auto &s : list(prm.get("twin held-out amplitudes")))
      twin_heldout_amplitudes.push_back(
        list_number("twin held-out amplitudes", s));
    twin_confinements_kpa.clear();
    for (const auto &s : list(prm.get("twin confinements")))
      twin_confinements_kpa.push_back(list_number("twin confinements", s));
    twin_confinement_floor =
      from_keyword(confinement_floor_keywords,
                   prm.get("twin confinement floor"),
                   "gap diagnosis/twin confinement floor");
    twin_noise_seed = prm.get_integer("twin noise seed");
    twin_noise_draws = prm.get_integer("twin noise draws");
    twin_model_noise =
      from_keyword(twin_model_noise_keywords, prm.get("twin model noise"),
                   "gap diagnosis/twin model noise");
    twin_drawn_noise =
      from_keyword(twin_drawn_noise_keywords, prm.get("twin drawn noise"),
                   "gap diagnosis/twin drawn noise");
    twin_fit_noise =
      from_keyword(twin_fit_noise_keywords, prm.get("twin fit noise"),
                   "gap diagnosis/twin fit noise");
    fit_noise = from_keyword(fit_noise_keywords, prm.get("fit noise"),
                             "gap diagnosis/fit noise");
    confirm_top = prm.get_integer("confirm on full specimen");
    effect_settle_time = prm.get_double("effect settle time");
    unsteadiness_limit = prm.get_double("response unsteadiness limit");
    parallel_runs = prm.get_integer("parallel runs");
    band_edges.clear();
    for (const auto &s : list(prm.get("strain band edges")))
      band_edges.push_back(list_number("strain band edges", s));
    output_directory = prm.get("output directory");
    ranges.clear();
    for (const auto &n : effect_names())
      {
        prm.enter_subsection(n);
        EffectRange r;
        const auto v = list(prm.get("range"));
        if (v.size() == 1)
          throw InputError("'gap diagnosis/" + n + "/range' = '" +
                           prm.get("range") + "': give LOW, HIGH or nothing.");
        if (v.size() == 2)
          {
            r.low = list_number(n + "/range", v[0]);
            r.high = list_number(n + "/range", v[1]);
          }
        r.grid_points = prm.get_integer("grid points");
        ranges[n] = r;
        prm.leave_subsection();
      }
    prm.leave_subsection();
    validate();
  }

  void GapParameters::validate() const
  {
    for (const auto &c : candidates)
      {
        bool known = false;
        for (const auto &n : effect_names())
          known = known || n == c;
        if (!known)
          throw InputError("'gap diagnosis/candidates': '" + c +
                           "' is not an effect of the catalogue (" +
                           all_effects() + ").");
      }
    for (std::size_t k = 1; k < band_edges.size(); ++k)
      if (!(band_edges[k] > band_edges[k - 1]))
        throw InputError("'gap diagnosis/strain band edges' must increase.");
    for (const auto &[name, r] : ranges)
      if ((r.low != 0.0 || r.high != 0.0) && !(r.high > r.low))
        {
          std::ostringstream text;
          text << r.low << ", " << r.high;
          throw InputError("'gap diagnosis/" + name + "/range' = '" +
                           text.str() + "': HIGH must exceed LOW.");
        }
    for (std::size_t k = 0; k < twin_confinements_kpa.size(); ++k)
      for (std::size_t m = 0; m < k; ++m)
        if (twin_confinements_kpa[k] == twin_confinements_kpa[m])
          {
            std::ostringstream text;
            text << twin_confinements_kpa[k] << " kPa";
            throw InputError(
              "'gap diagnosis/twin confinements': " + text.str() +
              " is given twice; allowed: other pressures in "
              "[1, 1e5] kPa than the screening case's own, each "
              "once.");
          }
  }
} // namespace torshear::gap
