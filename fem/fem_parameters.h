#ifndef TORSHEAR_FEM_FEM_PARAMETERS_H
#define TORSHEAR_FEM_FEM_PARAMETERS_H

#include "fem/shear_stress_law.h"

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace torshear::fem
{
  /** @brief What the top of the continuum model is driven by. */
  enum class TorsionControl
  {
    twist, ///< a prescribed top twist
    torque ///< an applied top torque
  };
  constexpr KeywordTable<TorsionControl, 2> torsion_control_keywords{
    {{TorsionControl::twist, "twist"}, {TorsionControl::torque, "torque"}}};

  /**
   * @brief Inputs of the axisymmetric torsion model ('continuum' subsection),
   * docs/theory/continuum_torsion.md; SI units.
   */
  struct FemParameters
  {
    // geometry and discretisation
    double radius = 0.025;        ///< R [m]
    double inner_radius = 0.0;    ///< R_i [m]; 0: solid cylinder
    double height = 0.1;          ///< H [m]
    double band_height = 0.0;     ///< rigid top band [m]; 0: top face only
    unsigned int degree = 2;      ///< Lagrange degree [-]
    unsigned int refinements = 3; ///< global refinements [-]

    // shear modulus field
    ShearStressLaw::Kind law = ShearStressLaw::Kind::elastic;
    double shear_modulus = 100.0e6;          ///< G_ref [Pa]
    double reference_pressure = 100.0e3;     ///< p_ref [Pa]
    double pressure_exponent = 0.0;          ///< n [-]
    double confining_pressure = 100.0e3;     ///< p_c at the top [Pa]
    double unit_weight = 0.0;                ///< gamma_d [N/m^3]; 0: none
    double earth_pressure_coefficient = 0.5; ///< K0 [-]
    double reference_strain = 6.0e-4;        ///< gamma_r [-]
    double curvature = 1.0; ///< a of the Darendeli backbone [-]

    // loading
    TorsionControl control = TorsionControl::twist;
    std::vector<double> amplitudes{1.0e-4}; ///< [rad] or [N m]
    unsigned int cycles = 2;                ///< per amplitude; 0: monotonic
    unsigned int steps_per_cycle = 80;      ///< [-]
    double representative_radius = 0.8;     ///< r/R of the lab's strain [-]

    // Newton
    double newton_tolerance = 1.0e-10; ///< relative residual [-]
    unsigned int newton_max_iterations = 30;

    // output
    std::string output_directory = "output/continuum";
    std::vector<double> profile_heights{0.5}; ///< z/H for tau(r), T(r) [-]
    bool write_vtu = true;

    static void declare(dealii::ParameterHandler &prm);
    void parse(dealii::ParameterHandler &prm);
    /** @brief Cross-entry checks; InputError naming the path and range. */
    void validate() const;

    /** @brief Polar moment of the cross-section J = pi (R^4 - R_i^4) / 2. */
    double polar_moment() const;
  };
} // namespace torshear::fem

#endif
