#ifndef TORSHEAR_DEM_WALL_MOTION_PARAMETERS_H
#define TORSHEAR_DEM_WALL_MOTION_PARAMETERS_H

#include "dem/dem_parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>
#include <vector>

/**
 * @file The 'dem/walls', 'dem/motion', 'dem/output' and 'dem/watchdog'
 * subsections of DemParameters (declared and parsed in
 * wall_motion_parameters.cc and output_parameters.cc, validated in
 * DemParameters::validate()).
 */
namespace torshear::dem::internal
{
  /** @brief "x, y, z" to three numbers (missing ones 0). */
  std::array<double, 3> vector3(const std::string &text);

  /** @brief The planes and cylinders of 'dem/walls'. */
  void declare_walls(dealii::ParameterHandler &prm);
  void parse_walls(dealii::ParameterHandler &prm,
                   std::vector<DemParameters::PlaneSpec> &planes,
                   std::vector<DemParameters::CylinderSpec> &cylinders);

  /** @brief The motion groups of 'dem/motion'. */
  void declare_motion(dealii::ParameterHandler &prm);
  void parse_motion(dealii::ParameterHandler &prm,
                    std::vector<DemParameters::MotionSpec> &motion_groups);
  /** @brief 'dem/output' and 'dem/watchdog' (output_parameters.cc). */
  void declare_output(dealii::ParameterHandler &prm);
  void parse_output(dealii::ParameterHandler &prm, DemParameters &p);
} // namespace torshear::dem::internal

#endif
