#ifndef TORSHEAR_COUPLING_ANALYSIS_CURVES_PARAMETERS_H
#define TORSHEAR_COUPLING_ANALYSIS_CURVES_PARAMETERS_H

#include "coupling/analysis/curve_fit.h"

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace torshear::coupling
{
  /** @brief Inputs of `torshear curves` ('curves' subsection). */
  struct CurvesParameters
  {
    std::string lab_data = "data/lab/lab_tests.csv"; ///< relative to the .prm
    std::vector<std::string> tests{"TS1-100-01", "TS2-100-01"};
    std::vector<DegradationModel> models{DegradationModel::darendeli,
                                         DegradationModel::menq,
                                         DegradationModel::hardin_drnevich};
    std::vector<std::string> noise_tests{"TS1-100-01", "TS1-100-02"};
    std::vector<double> band_edges{1.0e-3, 1.0e-2}; ///< [%]
    /// optional extra figures: time,gamma,tau records (loops), z,twist,gamma
    /// profiles along the height, r,torque cumulative torque (SI units)
    std::vector<std::string> loop_series, height_profiles, torque_profiles;
    std::string output_directory = "output/curves";
    bool plot = true;
    std::string input_directory = ".";

    static void declare(dealii::ParameterHandler &prm);
    void parse(dealii::ParameterHandler &prm);
    void validate() const;
  };
} // namespace torshear::coupling

#endif
