#ifndef TORSHEAR_COUPLING_GAP_PARAMETERS_H
#define TORSHEAR_COUPLING_GAP_PARAMETERS_H

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <string>
#include <vector>

namespace torshear::coupling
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

  /** @brief Inputs of `torshear gap` ('gap diagnosis' subsection). */
  struct GapParameters
  {
    std::string screening_case = "g1_screening.prm"; ///< relative to the .prm
    std::string full_case = "g1_ts_test.prm";        ///< relative to the .prm
    std::string lab_data = "../data/lab/lab_tests.csv";
    std::vector<LabTestChoice> fit_tests, heldout_tests;
    std::vector<std::string> noise_tests{"TS1-100-01", "TS1-100-02"};
    std::map<std::string, std::string> heldout_cases; ///< test id -> case
    std::vector<std::string> candidates; ///< effect names
    std::map<std::string, EffectRange> ranges;
    std::vector<unsigned int> screening_seeds{1};
    bool twins = true;
    double twin_planted_fraction = 0.63;
    std::string twin_planted_from = "baseline"; ///< or "range low"
    std::vector<double> twin_heldout_amplitudes{4e-4, 4e-3}; ///< [%]
    /// other confining pressures of the twins' fitting data [kPa] (empty:
    /// the screening case's own alone)
    std::vector<double> twin_confinements_kpa;
    /// "own": each twin confinement's emulated fits divide by its own
    /// library's emulation error; "first": by the first confinement's
    std::string twin_confinement_floor = "own";
    unsigned int twin_noise_seed = 1;
    unsigned int twin_noise_draws = 5; ///< noise realisations per twin
    /// "emulation error" or "model scatter" (cycles and packings)
    std::string twin_model_noise = "emulation error";
    std::string twin_drawn_noise = "lab spread"; ///< or "twin floor"
    std::string twin_fit_noise = "by level";     ///< or "twin floor"
    std::string fit_noise = "one floor";         ///< or "by level"
    unsigned int confirm_top = 1;
    double effect_settle_time = 0.02; ///< at rest before a DEM-effect twist [s]
    double unsteadiness_limit = 0.5; ///< quality gate of effect runs [-]
    unsigned int parallel_runs = 2;  ///< DEM runs side by side (processes)
    std::vector<double> band_edges{1.0e-3, 1.0e-2}; ///< [%]
    std::string output_directory = "output/g1_gap";
    std::string input_directory = ".";

    static void declare(dealii::ParameterHandler &prm);
    void parse(dealii::ParameterHandler &prm);
  };
} // namespace torshear::coupling

#endif
