#ifndef TORSHEAR_DEM_SPECIMEN_MEASUREMENT_H
#define TORSHEAR_DEM_SPECIMEN_MEASUREMENT_H

#include "dem/contact_record.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace torshear::dem
{
  struct ParticleArrays;

  /** @brief An axis-aligned measurement box [m]. */
  struct MeasurementBox
  {
    std::array<double, 3> lo, hi;
    bool contains(double x, double y, double z) const
    {
      return x >= lo[0] && x < hi[0] && y >= lo[1] && y < hi[1] && z >= lo[2] &&
             z < hi[2];
    }
    double volume() const
    {
      return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    }
  };

  /** @brief The study's volumes: a vertical slice |y| < t/2 in n strips. */
  std::vector<MeasurementBox> slice_strips(double radius, double thickness,
                                           double z_min, double z_max,
                                           unsigned int n_strips);

  /**
   * @brief Local stress by Love-Weber particle stresses with the porosity
   * correction of the study (docs/theory/specimen.md, eqs. 4-5):
   * sigma = (1/V) sum_{p in box} sum_{c of p} (x_c - x_p) (x) f_c,
   * V = sum V_p / (1 - n), n the porosity of the box (centres inside).
   * Tension positive. Row-major 3 x 3 [Pa].
   */
  std::array<double, 9> local_stress(const ParticleArrays &p,
                                     const std::vector<ContactRecord> &contacts,
                                     const MeasurementBox &box);

  /**
   * @brief The same for any region: `contains` selects particles by their
   * centre, `region_volume` is the region's volume [m^3].
   */
  std::array<double, 9>
  local_stress(const ParticleArrays &p,
               const std::vector<ContactRecord> &contacts,
               const std::function<bool(double, double, double)> &contains,
               double region_volume);

  /**
   * @brief Overburden of the particles centred above z over the area A:
   * sigma_v(z) = g / A sum_{z_p > z} m_p [Pa] (the geostatic line of a
   * column with frictionless walls).
   */
  double overburden(const ParticleArrays &p, double z, double area,
                    double gravity);

  /** @brief Mean stress p = -tr(sigma)/3 (compression positive) [Pa]. */
  double mean_stress(const std::array<double, 9> &sigma);

  /** @brief Void ratio of the box from the particle centres inside [-]. */
  double void_ratio(const ParticleArrays &p, const MeasurementBox &box);

  /** @brief Coordination number 2 N_c / N over the particles [-]. */
  double coordination_number(const std::vector<ContactRecord> &contacts,
                             unsigned int n_particles);

  /** @brief Twist of each horizontal strip (its least-squares rigid rotation). */
  struct StripTwist
  {
    std::vector<double> z;     ///< their mean height, same weights [m]
    std::vector<double> twist; ///< least-squares rigid rotation about z [rad]
    std::vector<unsigned int> n_particles; ///< the grains that made `twist`
    /// the same rotation of every grain of the strip, none cut (equal to
    /// `twist` when the outlier cut is off) [rad]
    std::vector<double> twist_all;
    std::vector<unsigned int> n_cut; ///< grains left out as outliers
  };

  /**
   * @brief Twist of every particle from its reference position (by id),
   * atan2 of the cross and dot products of the horizontal radius vectors,
   * and per strip of [z_min, z_max] the least-squares rigid rotation of its
   * particles: theta_k = sum r_i^2 phi_i / sum r_i^2 (r_i the reference
   * distance from the axis), which minimises the squared tangential
   * displacement misfit sum (r_i theta - r_i phi_i)^2; an inner grain's
   * angle, whose noise grows as 1/r, weighs as little as its arc. The
   * strip's height is the mean with the same weights (where a twist linear
   * in z is sampled exactly).
   * Particles closer than r_min to the axis are skipped (their angle is
   * ill-defined). type >= 0: only the particles of that type (the soil).
   * z_ref (by id) not empty: Lagrangian strips, a particle belongs to the
   * strip of its reference height and radius whatever it does since (a
   * grain crossing a strip boundary does not move the strips' means);
   * empty: the strip it is in now.
   * outlier_cut > 0: a grain whose angle is further than outlier_cut
   * scaled median absolute deviations (1.4826 MAD, the standard deviation
   * of a normal sample) from the strip's median angle is left out of
   * theta_k and of the height: the rattlers (fines loose in the skeleton's
   * voids, which wander by millimetres while the skeleton turns by
   * micro-radians) do not carry the strip's twist. 0: every grain.
   */
  StripTwist strip_twist(const ParticleArrays &p,
                         const std::vector<double> &x_ref,
                         const std::vector<double> &y_ref, double z_min,
                         double z_max, unsigned int n_strips, double r_min,
                         int type = -1, const std::vector<double> &z_ref = {},
                         double outlier_cut = 0.0);

  /**
   * @brief The positions of `p` indexed by particle id (the reference of
   * strip_twist); ids not in `p` get 0.
   */
  void positions_by_id(const ParticleArrays &p, std::vector<double> &x_ref,
                       std::vector<double> &y_ref, std::vector<double> &z_ref);

  /** @brief gamma(z) = r d theta / dz between strips (central) [-]. */
  std::vector<double> shear_strain_profile(const StripTwist &t, double r);

  /**
   * @brief Torque about the z axis transmitted from a set of particles
   * (the glued band) to the rest: sum over band/other contacts of the
   * moment at the contact point of the force on the band particle, plus its
   * axial contact torque [N m].
   */
  double band_torque(const std::vector<ContactRecord> &contacts,
                     const std::function<bool(std::uint64_t)> &in_band);

  /**
   * @brief Cumulative torque through the horizontal plane z = z0: for each
   * radius r_k, the moment about the axis of the forces of the contacts
   * that cross the plane with contact point inside r_k (force on the upper
   * particle from the lower) [N m].
   */
  std::vector<double>
  cumulative_torque(const std::vector<ContactRecord> &contacts, double z0,
                    const std::vector<double> &radii);
} // namespace torshear::dem

#endif
