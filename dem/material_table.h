#ifndef TORSHEAR_DEM_MATERIAL_TABLE_H
#define TORSHEAR_DEM_MATERIAL_TABLE_H

#include <string>
#include <vector>

namespace torshear::dem
{
  /** @brief Properties of one material (SI units). */
  struct Material
  {
    std::string name = "glass";
    double young_modulus = 63.0e9; ///< E [Pa]
    double poisson_ratio = 0.256;  ///< nu [-]
    double density = 2500.0;       ///< rho [kg/m^3]
    double restitution = 0.2;      ///< e [-]
    double friction = 0.2;         ///< sliding friction mu [-]
    double rolling_friction = 0.0; ///< rolling friction mu_r [-]
  };

  /**
   * @brief Mixed properties of a pair of materials
   * (docs/theory/contact_hertz_mindlin.md, eqs. 1-4).
   */
  struct PairProperties
  {
    double e_star;           ///< effective Young modulus Y* [Pa]
    double g_star;           ///< effective shear modulus G* [Pa]
    double beta;             ///< ln e / sqrt(ln^2 e + pi^2) [-] (<= 0)
    double friction;         ///< mu [-]
    double rolling_friction; ///< mu_r [-]
  };

  /** @brief Mixes one pair of materials. */
  PairProperties mix(const Material &a, const Material &b);

  /** @brief beta(e) of LIGGGHTS' Hertz damping; beta(1) = 0. */
  double damping_beta(double restitution);

  /**
   * @brief The materials of a run and the dense n x n table of their mixed
   * pair properties; mixing happens once, in set_materials().
   */
  class MaterialTable
  {
  public:
    void set_materials(const std::vector<Material> &materials);

    unsigned int n_types() const
    {
      return static_cast<unsigned int>(materials_.size());
    }
    const Material &material(const unsigned int t) const
    {
      return materials_[t];
    }
    const PairProperties &pair(const unsigned int a, const unsigned int b) const
    {
      return pairs_[a * n_types() + b];
    }
    /** @brief Index of a material by name; throws InputError if unknown. */
    unsigned int index_of(const std::string &name,
                          const std::string &parameter_path) const;

  private:
    std::vector<Material> materials_;
    std::vector<PairProperties> pairs_;
  };
} // namespace torshear::dem

#endif
