#ifndef TORSHEAR_COUPLING_TORSION_CONTINUUM_REPORT_H
#define TORSHEAR_COUPLING_TORSION_CONTINUUM_REPORT_H

#include "fem/fem_parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <ostream>
#include <string>

namespace torshear::coupling
{
  /**
   * @brief Runs the continuum torsion test: every amplitude (cycles of
   * theta = A sin(2 pi t), or a ramp), then per amplitude G and D from the
   * loops computed the lab way (gamma = theta r / H, tau = r T / J at
   * r = 0.8 R) beside the local values of the law at mid-height, profiles
   * along the height and radius at the first peak, VTU/PVD, CSV and plots.
   * @param[in] progress rank-0 stream, or nullptr on other ranks
   */
  void run_continuum(const fem::FemParameters &p,
                     const dealii::ParameterHandler &prm,
                     const std::string &script_directory,
                     std::ostream *progress);
} // namespace torshear::coupling

#endif
