#ifndef TORSHEAR_DEM_SPECIMEN_STATE_H
#define TORSHEAR_DEM_SPECIMEN_STATE_H

#include <cstdint>
#include <string>
#include <vector>

namespace torshear::dem
{
  class DemSolver;
  class SpecimenBuilder;

  /** @brief The study's slice strips: local stress and void ratio. */
  struct StripProfile
  {
    std::vector<double> z_mid;       ///< [m]
    std::vector<double> mean_stress; ///< p = -tr(sigma)/3 [Pa]
    std::vector<double> sigma_xx;    ///< horizontal, along the slice [Pa]
    std::vector<double> sigma_zz;    ///< vertical [Pa] (compression > 0)
    std::vector<double> void_ratio;  ///< [-]
    std::vector<unsigned int> n_particles;
  };

  /** @brief What the study measured on a prepared specimen. */
  struct SpecimenSummary
  {
    unsigned int n_soil = 0;
    double height = 0.0;            ///< cap bottom, or highest soil top [m]
    double void_ratio = 0.0;        ///< pi R^2 H / V_s - 1 [-]
    double void_ratio_core = 0.0;   ///< slab 0.2-0.8 H, centres inside [-]
    double coordination = 0.0;      ///< soil-soil contacts, 2 N_c / N [-]
    double rms_speed = 0.0;         ///< of the integrated particles [m/s]
    double strip_mean_stress = 0.0; ///< average of the strips' p [Pa]
    /// upward contact force on the cap (+ glued band) from the soil and
    /// from the membrane spheres [N]
    double cap_force_soil = 0.0, cap_force_membrane = 0.0;
    /// outward radial contact force on the tethered membrane spheres from
    /// the soil and from other membrane spheres (hoop contacts) [N]
    double membrane_force_soil = 0.0, membrane_force_membrane = 0.0;
    /// membrane_force_soil over the lateral area of the tethered spheres
    /// (their tributary areas): the confinement the soil feels [Pa]
    double lateral_pressure = 0.0;
    StripProfile strips;
  };

  /**
   * @brief A free grain whose centre is further than this many specimen
   * radii from the axis has left the specimen through the membrane: a
   * confined grain's centre stays within R plus the membrane's bulge, a few
   * percent of R [-].
   */
  constexpr double escape_radius_factor = 1.2;
  /** @brief More escaped grains than this fraction of the soil fail the
   * build: the specimen has lost part of itself [-]. */
  constexpr double max_escaped_fraction = 0.01;

  /**
   * @brief rms speed of the free particles and of the vertical motion of
   * rigid bodies [m/s]: the rest test (tethered membrane spheres, light
   * and driven by the pressure, are left out). With `escape_radius` > 0
   * the free particles further than it from the axis are left out too (a
   * grain lost through the membrane slides on the frictionless base for
   * ever: 2.9 m/s kept a 640-grain specimen at 0.13 m/s rms).
   */
  double rms_speed(const DemSolver &solver, double escape_radius = 0.0);

  /** @brief The free particles further than `escape_radius` from the axis:
   * their number and the first one's id (escaped grains). */
  struct EscapedGrains
  {
    unsigned int count = 0;
    unsigned int of = 0; ///< the free particles (soil) counted
    std::uint64_t first_id = 0;
    double fraction() const { return of > 0 ? double(count) / of : 0.0; }
  };
  EscapedGrains escaped_grains(const DemSolver &solver, double escape_radius);

  /**
   * @brief Largest resultant force on a rigid body free to translate,
   * relative to its applied load (or weight if larger) [-]: the body is in
   * equilibrium when this is small.
   */
  double rigid_body_imbalance(const DemSolver &solver);

  /**
   * @brief Largest relative miss of a membrane servo: |C / C_target - 1|
   * over the tethered groups with a target (0 if none) [-].
   */
  double membrane_servo_error(const DemSolver &solver);

  /**
   * @brief Measures the specimen in the study's volumes (slice of
   * thickness `slice` through the axis, n_strips strips over [0, H]); soil
   * particles only, their contacts with every partner particle
   * (docs/theory/specimen.md, eqs. 4-5).
   */
  SpecimenSummary summarize_specimen(const DemSolver &solver,
                                     const SpecimenBuilder &builder,
                                     double slice = 6.0e-3,
                                     unsigned int n_strips = 10);

  /** @brief The strips as CSV with units in the header. */
  std::string strips_csv(const StripProfile &s);
} // namespace torshear::dem

#endif
