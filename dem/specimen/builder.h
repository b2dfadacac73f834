#ifndef TORSHEAR_DEM_SPECIMEN_BUILDER_H
#define TORSHEAR_DEM_SPECIMEN_BUILDER_H

#include "dem/dem_parameters.h"
#include "dem/particle_arrays.h"
#include "dem/specimen/geometry.h"
#include "dem/specimen/parameters.h"

#include <string>
#include <vector>

namespace torshear::dem
{
  /** @brief One preparation stage: its complete run and its stop rule. */
  struct SpecimenStage
  {
    std::string name;         ///< phase1 | phase2_seating | phase2 | phase3
    std::string title;        ///< for progress lines and the report
    DemParameters parameters; ///< the run of this stage
    ParticleArrays initial;   ///< start state (empty: phase-1 insertion)
    StageTiming timing;
  };

  /**
   * @brief Assembles the stages of the specimen (docs/theory/specimen.md,
   * "Preparation") from the 'dem' and 'specimen' inputs: each stage's
   * materials, walls, particles and motion groups from the end state of
   * the stage before. Holds no state of a run and writes nothing.
   */
  class SpecimenBuilder
  {
  public:
    /** Validates the combination; InputError naming the entry. */
    SpecimenBuilder(const DemParameters &base, const SpecimenParameters &s);

    static constexpr unsigned int n_stages = 4;
    /** Stage names in order; the phases end after stages 0, 2 and 3. */
    static const std::vector<std::string> &stage_names();
    /** Phase number (1-3) a stage belongs to. */
    static unsigned int phase_of(unsigned int stage);
    /** First stage of a phase. */
    static unsigned int first_stage_of(unsigned int phase);

    /**
     * @brief Stage k from the end state of stage k-1 (ignored for k = 0).
     */
    SpecimenStage stage(unsigned int k, const ParticleArrays &previous) const;

    /**
     * @brief The cyclic twist of a confined specimen (the end state of
     * phase 3): the cap and glued band turn by the schedule (segments
     * {t_k, theta_k, f_k}, docs/theory/torsion_test.md) under the held axial
     * load, the base band stays fixed, the membrane keeps its servo;
     * output into dem/output/directory + "/" + name.
     */
    SpecimenStage
    twist_stage(const ParticleArrays &confined,
                const std::vector<std::array<double, 3>> &schedule,
                double end_time, const std::string &name) const;

    /** Specimen radius R (the mould) [m]. */
    double radius() const { return radius_; }
    /** Material indices of soil, cap and membrane. */
    unsigned int soil_type() const { return soil_type_; }
    unsigned int cap_type() const { return cap_type_; }
    unsigned int membrane_type() const { return membrane_type_; }
    /** Axial load p pi R^2 [N]. */
    double axial_load() const;
    /** Soil surface per membrane sphere, 2 pi R H_m / N [m^2]. */
    double membrane_tributary_area() const;
    const SpecimenParameters &specimen() const { return s_; }

    /** Height of the cap's lower face (lowest cap sphere bottom) [m]. */
    double cap_bottom(const ParticleArrays &p) const;

  private:
    DemParameters materials_for(unsigned int stage) const;
    /** The cap's rigid body: vertical translation free under p pi R^2. */
    MotionGroup loaded_cap() const;
    /** Phase 2a: the cap spheres above the deposit, loaded axially. */
    void add_seating_cap(SpecimenStage &st,
                         const ParticleArrays &previous) const;
    /** Phase 2b: the top band glued to the cap, the bottom band fixed. */
    void add_glued_bands(SpecimenStage &st,
                         const ParticleArrays &previous) const;
    /** Phase 3: the membrane spheres, sealed to the cap or tethered. */
    void add_membrane(SpecimenStage &st, const ParticleArrays &previous) const;
    /** The membrane layout moved inwards onto the specimen surface. */
    Centres wrapped_membrane(const ParticleArrays &previous) const;
    /** The tether (and optional servo) of @p n_tethered membrane spheres. */
    MotionGroup membrane_tether(std::size_t n_tethered) const;
    /** The largest soil sphere radius in @p p [m]. */
    double largest_soil_radius(const ParticleArrays &p) const;

    DemParameters base_;
    SpecimenParameters s_;
    double radius_ = 0.025;
    unsigned int soil_type_ = 0, cap_type_ = 0, membrane_type_ = 0;
  };
} // namespace torshear::dem

#endif
