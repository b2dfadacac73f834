#ifndef TORSHEAR_COUPLING_EXCHANGE_MEMBRANE_CONTACT_H
#define TORSHEAR_COUPLING_EXCHANGE_MEMBRANE_CONTACT_H

#include "coupling/exchange/closest_point.h"
#include "fem/membrane/membrane_forces.h"

#include <array>
#include <vector>

namespace torshear::coupling
{
  /** @brief Spheres as the DEM holds them (structure of arrays): positions
   * and radii read, contact forces added. */
  struct SphereView
  {
    unsigned int n = 0;
    const double *x = nullptr, *y = nullptr, *z = nullptr, *radius = nullptr;
    const double *vx = nullptr, *vy = nullptr, *vz = nullptr; ///< or null
    const double *mass = nullptr;                             ///< or null
    double *fx = nullptr, *fy = nullptr, *fz = nullptr;
  };

  /** @brief 1/E* = (1 - nu_s^2)/E_s + (1 - nu_m^2)/E_m: a sphere on the
   * membrane as on a half-space of its material [Pa]. */
  double membrane_contact_modulus(double sphere_modulus, double sphere_poisson,
                                  double membrane_modulus,
                                  double membrane_poisson);

  /**
   * @brief Frictionless Hertz contact of spheres with the FE membrane
   * (docs/theory/membrane.md, "Contact"): against the tangent plane at the
   * closest point of the cell a sphere overlaps most, F = 4/3 E* sqrt(r)
   * delta^3/2 along the membrane's normal. The force on the membrane goes
   * to the cell's four nodes through the shape functions at that point, the
   * opposite force to the sphere: both sum to zero to round-off. A sphere
   * whose centre has crossed the membrane is pushed back (delta = r + d),
   * so grains cannot leak through it.
   *
   * Candidate cells per sphere come from a bounding-box tree (Boost.
   * Geometry's R-tree) of the cells widened by the skin, rebuilt with the
   * DEM's Verlet rule: when a sphere's and a node's displacement since the
   * last build could together close the skin.
   */
  class MembraneContact
  {
  public:
    /**
     * `restitution` < 1 adds the DEM's viscoelastic normal dashpot
     * (dem/contact_models/damping_viscoelastic.h) on the normal velocity
     * of the sphere relative to the membrane's point, with m* the reduced
     * mass of the sphere and that point (set_membrane_mass); it needs the spheres' velocities and
     * masses and the membrane's nodal velocities.
     */
    MembraneContact(const fem::MembraneKernelData &kernel, double e_star,
                    double skin, double restitution = 1.0);

    /** @brief The membrane's nodal velocities, for the dashpot. */
    void set_membrane_velocity(const fem::NodalVectors *v) { velocity_ = v; }
    /** @brief Its lumped nodal masses [kg]: the dashpot's m* is then the
     * reduced mass of the sphere and the contact point, m_p = 1 / sum
     * N_a^2 / m_a (without them, the sphere's mass: a dashpot on a node
     * far lighter than the sphere is unstable at the DEM's step). */
    void set_membrane_mass(const std::vector<double> *m) { mass_ = m; }

    /** @brief Adds the contact forces at the current positions to the
     * spheres and to the membrane's nodal forces; returns the contacts. */
    unsigned int add_forces(const SphereView &spheres,
                            const fem::NodalVectors &membrane,
                            fem::NodalVectors &membrane_force);

    /**
     * @brief Node-on-sphere penalty instead of Hertz on the cells, for
     * grains larger than the cells (docs/theory/membrane.md, "Contact"):
     * every node closer to a sphere's centre than r + offset is pushed out
     * along the line from the centre with F = k_a A_n delta (+ the
     * dashpot), the opposite force on the sphere. k_a [Pa/m] is the
     * stiffness per area (E_m / t: the latex layer compressed across its
     * thickness), A_n the node's tributary area [m^2], offset half the
     * thickness [m]. With cells smaller than the grains, a grain presses on
     * several nodes and its force moves smoothly between them (the single
     * deepest cell of the Hertz law jumps, and feeds energy in).
     */
    void use_node_penalty(double stiffness_per_area,
                          std::vector<double> node_area, double offset);

    /** @brief The candidates are rebuilt at the next call (after a
     * restart, or when the spheres were renumbered). */
    void invalidate() { sx_.clear(); }

    /** @brief Elastic energy stored in the contacts at the last call [J]. */
    double elastic_energy() const { return energy_; }
    double largest_overlap() const { return largest_overlap_; } ///< [m]
    /** @brief Largest contact stiffness dF/d delta at the last call
     * [N/m]. */
    double largest_stiffness() const { return largest_stiffness_; }
    /** @brief Power dissipated by the dashpots at the last call [W]. */
    double dissipation_rate() const { return dissipation_rate_; }
    unsigned int n_builds() const { return n_builds_; }

  private:
    /** @brief The candidate cell a sphere overlaps most (overlap 0: none). */
    struct Touch
    {
      double overlap = 0.0;
      SurfacePoint point{};
      unsigned int cell = 0;
    };
    Touch deepest_touch(const SphereView &s, unsigned int i,
                        const fem::NodalVectors &m) const;
    double closing_speed(const SphereView &s, unsigned int i, const Touch &t,
                         const double (&shape)[4]) const;
    unsigned int add_node_forces(const SphereView &s,
                                 const fem::NodalVectors &m,
                                 fem::NodalVectors &f);
    /** The force of sphere i on node n (node penalty); false if apart. */
    bool node_touch(const SphereView &s, unsigned int i,
                    const fem::NodalVectors &m, unsigned int n,
                    fem::NodalVectors &f);
    /** m* of the dashpot: sphere and contact point in series. */
    double reduced_mass(double sphere, const Touch &t,
                        const double (&shape)[4]) const;
    bool stale(const SphereView &s, const fem::NodalVectors &m) const;
    void build(const SphereView &s, const fem::NodalVectors &m);
    /** node_candidates_ from the candidate cells (node penalty). */
    void collect_candidate_nodes(unsigned int n_spheres);

    std::vector<std::array<unsigned int, 4>> cells_;
    double e_star_, skin_;
    std::vector<unsigned int> offsets_, candidates_; ///< per sphere (CSR)
    /// node penalty: per sphere the nodes of its candidate cells, each once
    /// and in ascending order, so that a sphere's node forces are summed in
    /// an order that does not depend on when the list was built (a resumed
    /// run builds it at another step than the uninterrupted one)
    std::vector<unsigned int> node_offsets_, node_candidates_;
    std::vector<double> sx_, sy_, sz_; ///< at the last build
    fem::NodalVectors built_;          ///< nodes at the build
    double beta_ = 0.0;                ///< ln e / sqrt(ln^2 e + pi^2)
    const fem::NodalVectors *velocity_ = nullptr;
    const std::vector<double> *mass_ = nullptr;
    bool node_penalty_ = false;
    double stiffness_per_area_ = 0.0, offset_ = 0.0;
    std::vector<double> node_area_;
    double energy_ = 0.0, largest_overlap_ = 0.0, dissipation_rate_ = 0.0,
           largest_stiffness_ = 0.0;
    unsigned int n_builds_ = 0;
  };
} // namespace torshear::coupling

#endif
