#ifndef TORSHEAR_COUPLING_GAP_PARAMETERS_H
#define TORSHEAR_COUPLING_GAP_PARAMETERS_H

#include "common/keywords.h"

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace torshear::gap
{
  /** @brief A lab test to match: id and one frequency (NaN: every one). */
  struct LabTestChoice
  {
    std::string id;
    double frequency_hz; ///< NaN: all frequencies of the test
    std::string label() const;
  };

  /** @brief A candidate's range and runs ('gap diagnosis/<effect>'). */
  struct EffectRange
  {
    double low = 0.0, high = 0.0; ///< both 0: the catalogue's range
    unsigned int grid_points = 0; ///< 0: the catalogue's number
  };

  /** @brief Where a twin's planted fraction is counted from. */
  enum class PlantedFrom
  {
    baseline, ///< from the baseline towards the range end farther from it
    range_low ///< from the low end of the range towards the high end
  };
  constexpr KeywordTable<PlantedFrom, 2> planted_from_keywords{
    {{PlantedFrom::baseline, "baseline"},
     {PlantedFrom::range_low, "range low"}}};

  /** @brief What the twins' fits divide by beside the lab's spread. */
  enum class TwinModelNoise
  {
    emulation_error, ///< the screening library's leave-one-out error
    model_scatter    ///< cycles and packings of the DEM
  };
  constexpr KeywordTable<TwinModelNoise, 2> twin_model_noise_keywords{
    {{TwinModelNoise::emulation_error, "emulation error"},
     {TwinModelNoise::model_scatter, "model scatter"}}};

  /** @brief The noise drawn on the twins' truths. */
  enum class TwinDrawnNoise
  {
    lab_spread, ///< the lab's spread alone
    twin_floor  ///< the twins' floor
  };
  constexpr KeywordTable<TwinDrawnNoise, 2> twin_drawn_noise_keywords{
    {{TwinDrawnNoise::lab_spread, "lab spread"},
     {TwinDrawnNoise::twin_floor, "twin floor"}}};

  /** @brief What a fit divides by: one floor, or each fit its own. */
  enum class FitFloor
  {
    by_level, ///< measurement-level fits by the drawn noise, DEM-level by the floor
    one_floor, ///< every fit by one floor
  };
  /// keywords of 'fit noise' (the real data)
  constexpr KeywordTable<FitFloor, 2> fit_noise_keywords{
    {{FitFloor::by_level, "by level"}, {FitFloor::one_floor, "one floor"}}};
  /// keywords of 'twin fit noise' (its one floor is the twins' floor)
  constexpr KeywordTable<FitFloor, 2> twin_fit_noise_keywords{
    {{FitFloor::by_level, "by level"}, {FitFloor::one_floor, "twin floor"}}};

  /** @brief The floor of a twin confinement's emulated fits. */
  enum class ConfinementFloor
  {
    own,  ///< its own library's emulation error
    first ///< the first confinement's
  };
  constexpr KeywordTable<ConfinementFloor, 2> confinement_floor_keywords{
    {{ConfinementFloor::own, "own"}, {ConfinementFloor::first, "first"}}};

  /** @brief Inputs of `torshear gap` ('gap diagnosis' subsection). */
  struct GapParameters
  {
    std::string screening_case = "g1_screening.prm"; ///< relative to the .prm
    std::string full_case = "g1_ts_test.prm";        ///< relative to the .prm
    std::string lab_data = "../data/lab/lab_tests.csv";
    std::vector<LabTestChoice> fit_tests{{"TS1-100-01", 0.1}};
    std::vector<LabTestChoice> heldout_tests{
      {"TS1-100-01", 0.2}, {"TS1-100-01", 0.5}, {"TS1-100-01", 1.0},
      {"TS1-100-01", 2.0}, {"TS1-100-02", NAN}, {"TS2-100-01", NAN}};
    std::vector<std::string> noise_tests{"TS1-100-01", "TS1-100-02"};
    std::map<std::string, std::string> heldout_cases{
      {"TS2-100-01", "g2_ts_test.prm"}}; ///< test id -> case
    std::vector<std::string> candidates; ///< effect names
    std::map<std::string, EffectRange> ranges;
    std::vector<unsigned int> screening_seeds{1};
    bool twins = true;
    double twin_planted_fraction = 0.63;
    PlantedFrom twin_planted_from = PlantedFrom::baseline;
    std::vector<double> twin_heldout_amplitudes{4e-4, 4e-3}; ///< [%]
    /// other confining pressures of the twins' fitting data [kPa] (empty:
    /// the screening case's own alone)
    std::vector<double> twin_confinements_kpa;
    /// each twin confinement's emulated fits divide by its own library's
    /// emulation error, or by the first confinement's
    ConfinementFloor twin_confinement_floor = ConfinementFloor::own;
    unsigned int twin_noise_seed = 1;
    unsigned int twin_noise_draws = 5; ///< noise realisations per twin
    TwinModelNoise twin_model_noise = TwinModelNoise::emulation_error;
    TwinDrawnNoise twin_drawn_noise = TwinDrawnNoise::lab_spread;
    FitFloor twin_fit_noise = FitFloor::by_level;
    FitFloor fit_noise = FitFloor::one_floor;
    unsigned int confirm_top = 1;
    double effect_settle_time = 0.02; ///< at rest before a DEM-effect twist [s]
    double unsteadiness_limit = 0.5;  ///< quality gate of effect runs [-]
    unsigned int parallel_runs = 2;   ///< DEM runs side by side (processes)
    std::vector<double> band_edges{1.0e-3, 1.0e-2}; ///< [%]
    std::string output_directory = "output/g1_gap";
    std::string input_directory = ".";

    static void declare(dealii::ParameterHandler &prm);
    /** @brief Reads the subsection and validate()s it. */
    void parse(dealii::ParameterHandler &prm);
    /**
     * @brief The checks that need no case file: known candidates,
     * increasing band edges, ranges with HIGH > LOW, twin confinements each
     * once (InputError naming the entry, its value and what is allowed).
     */
    void validate() const;
  };
} // namespace torshear::gap

#endif
