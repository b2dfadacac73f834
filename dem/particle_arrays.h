#ifndef TORSHEAR_DEM_PARTICLE_ARRAYS_H
#define TORSHEAR_DEM_PARTICLE_ARRAYS_H

#include <cstdint>
#include <vector>

namespace torshear::dem
{
  /**
   * @brief State of the local spheres as structure of arrays (SI units).
   *
   * Holds no physics. Local particles occupy [0, n_local); ghost copies of
   * particles owned by other ranks (MPI decomposition) will occupy
   * [n_local, size()) and are never integrated.
   */
  struct ParticleArrays
  {
    std::vector<std::uint64_t> id;    ///< stable global id [-]
    std::vector<double> x, y, z;      ///< position [m]
    std::vector<double> vx, vy, vz;   ///< velocity [m/s]
    std::vector<double> wx, wy, wz;   ///< angular velocity [rad/s]
    std::vector<double> fx, fy, fz;   ///< force [N]
    std::vector<double> tx, ty, tz;   ///< torque [N m]
    std::vector<double> radius;       ///< [m]
    std::vector<double> mass;         ///< [kg]
    std::vector<double> inertia;      ///< moment of inertia 2/5 m r^2 [kg m^2]
    std::vector<double> inv_mass;     ///< 1 / mass [1/kg]
    std::vector<double> inv_inertia;  ///< 1 / inertia [1/(kg m^2)]
    std::vector<std::uint16_t> type;  ///< row in the MaterialTable
    std::vector<std::uint16_t> group; ///< motion group, 0 = free [-]

    unsigned int n_local = 0;

    /** @brief Number of stored particles (local and ghost). */
    unsigned int size() const { return static_cast<unsigned int>(x.size()); }

    /**
     * @brief Appends a free particle at rest.
     * @param[in] density [kg/m^3], radius [m], position [m]
     */
    void add(std::uint64_t global_id, double px, double py, double pz,
             double particle_radius, double density, std::uint16_t material);

    /** @brief Zeroes force and torque accumulators. */
    void clear_forces();

    /**
     * @brief Reorders every array: new index k holds old index order[k].
     */
    void reorder(const std::vector<unsigned int> &order);

    /** @brief Removes all particles. */
    void clear();
  };
} // namespace torshear::dem

#endif
