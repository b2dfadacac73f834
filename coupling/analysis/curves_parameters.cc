#include "coupling/analysis/curves_parameters.h"

#include "common/default_text.h"
#include "common/errors.h"

#include <deal.II/base/utilities.h>

#include <algorithm>

namespace torshear::coupling
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::List;
  using dealii::Patterns::MultipleSelection;

  void CurvesParameters::declare(dealii::ParameterHandler &prm)
  {
    const CurvesParameters d;
    prm.enter_subsection("curves");
    prm.declare_entry("lab data", default_text(d.lab_data), Anything(),
                      "Laboratory table (data/lab/README.md), relative to the "
                      ".prm file [-].");
    prm.declare_entry("tests", default_text(d.tests), List(Anything(), 1),
                      "Test ids to plot and fit; every frequency of a test is "
                      "shown, the fit pools them [-].");
    std::vector<std::string> model_names;
    for (const auto m : d.models)
      model_names.push_back(keyword_of(degradation_model_keywords, m));
    prm.declare_entry("models", default_text(model_names),
                      MultipleSelection(
                        selection_pattern(degradation_model_keywords)),
                      "Degradation models fitted to each test [-].");
    prm.declare_entry("noise tests", default_text(d.noise_tests),
                      List(Anything(), 1),
                      "Tests whose spread (between frequencies of one "
                      "specimen, between replicates at one frequency) is the "
                      "noise floor [-].");
    prm.declare_entry("strain band edges", default_text(d.band_edges),
                      List(Double(1.0e-8, 10.0), 1, 8),
                      "Edges between strain bands [%], increasing; default "
                      "small < 1e-3 <= medium < 1e-2 <= large. Range "
                      "[1e-8, 10].");
    prm.declare_entry(
      "loop series", "", List(Anything()),
      "CSV files with columns time,gamma,tau (s, -, Pa) whose "
      "hysteresis loops are plotted; relative to the .prm [-].");
    prm.declare_entry("height profiles", "", List(Anything()),
                      "CSV files with columns z,twist,gamma (m, rad, -): "
                      "twist and shear strain along the height [-].");
    prm.declare_entry("torque profiles", "", List(Anything()),
                      "CSV files with columns r,torque (m, N m): cumulative "
                      "torque against radius [-].");
    prm.declare_entry("output directory", default_text(d.output_directory),
                      Anything(), "Where tables and plots are written [-].");
    prm.declare_entry("plot", default_text(d.plot), Bool(),
                      "Draw the PNG and SVG figures with matplotlib [-].");
    prm.leave_subsection();
  }

  void CurvesParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("curves");
    lab_data = prm.get("lab data");
    tests = dealii::Utilities::split_string_list(prm.get("tests"), ',');
    models.clear();
    for (const auto &m :
         dealii::Utilities::split_string_list(prm.get("models"), ','))
      models.push_back(
        from_keyword(degradation_model_keywords, m, "curves/models"));
    noise_tests =
      dealii::Utilities::split_string_list(prm.get("noise tests"), ',');
    band_edges.clear();
    for (const auto &s :
         dealii::Utilities::split_string_list(prm.get("strain band edges"),
                                              ','))
      band_edges.push_back(dealii::Utilities::string_to_double(s));
    loop_series =
      dealii::Utilities::split_string_list(prm.get("loop series"), ',');
    height_profiles =
      dealii::Utilities::split_string_list(prm.get("height profiles"), ',');
    torque_profiles =
      dealii::Utilities::split_string_list(prm.get("torque profiles"), ',');
    output_directory = prm.get("output directory");
    plot = prm.get_bool("plot");
    prm.leave_subsection();
  }

  void CurvesParameters::validate() const
  {
    if (!std::is_sorted(band_edges.begin(), band_edges.end()) ||
        std::adjacent_find(band_edges.begin(), band_edges.end()) !=
          band_edges.end())
      throw InputError("'curves/strain band edges' must be strictly "
                       "increasing [%].");
    if (models.empty())
      throw InputError("'curves/models' names no model; allowed: " +
                       selection_pattern(degradation_model_keywords) + ".");
  }
} // namespace torshear::coupling
