#ifndef TORSHEAR_DEM_CONTACT_LAW_REGISTRY_H
#define TORSHEAR_DEM_CONTACT_LAW_REGISTRY_H

#include "dem/contact_law.h"
#include "dem/contact_models/damping_none.h"
#include "dem/contact_models/damping_viscoelastic.h"
#include "dem/contact_models/normal_hertz.h"
#include "dem/contact_models/rolling_epsd.h"
#include "dem/contact_models/rolling_none.h"
#include "dem/contact_models/tangential_mindlin.h"
#include "dem/contact_models/tangential_mindlin_incremental.h"
#include "dem/contact_models/tangential_none.h"

#include <string>
#include <variant>
#include <vector>

namespace torshear::dem
{
  /** The supported combinations; the first is the default of the study. */
  using HertzMindlinLaw =
    ContactLaw<HertzNormal, ViscoelasticDamping, MindlinTangential, NoRolling>;
  using HertzMindlinEpsdLaw = ContactLaw<HertzNormal, ViscoelasticDamping,
                                         MindlinTangential, EpsdRolling>;
  using HertzFrictionlessLaw =
    ContactLaw<HertzNormal, ViscoelasticDamping, NoTangential, NoRolling>;
  using HertzMindlinUndampedLaw =
    ContactLaw<HertzNormal, NoDamping, MindlinTangential, NoRolling>;
  using HertzElasticLaw =
    ContactLaw<HertzNormal, NoDamping, NoTangential, NoRolling>;
  using HertzMindlinEpsdUndampedLaw =
    ContactLaw<HertzNormal, NoDamping, MindlinTangential, EpsdRolling>;
  using HertzMindlinIncrementalLaw =
    ContactLaw<HertzNormal, ViscoelasticDamping, MindlinIncrementalTangential,
               NoRolling>;
  using HertzMindlinIncrementalUndampedLaw =
    ContactLaw<HertzNormal, NoDamping, MindlinIncrementalTangential, NoRolling>;

  using ActiveLaw =
    std::variant<HertzMindlinLaw, HertzMindlinEpsdLaw, HertzFrictionlessLaw,
                 HertzMindlinUndampedLaw, HertzElasticLaw,
                 HertzMindlinEpsdUndampedLaw, HertzMindlinIncrementalLaw,
                 HertzMindlinIncrementalUndampedLaw>;

  /** @brief Names of the policies of each role, for Patterns::Selection. */
  struct LawChoice
  {
    std::string normal = "hertz";
    std::string damping = "viscoelastic";
    std::string tangential = "mindlin";
    std::string rolling = "none";
  };

  /**
   * @brief The registered law with the given policies; InputError naming
   * 'dem/contact' and the supported combinations if there is none.
   */
  ActiveLaw make_law(const LawChoice &choice);

  /** @brief "normal/damping/tangential/rolling" of every registered law. */
  std::vector<std::string> registered_law_names();

  /** @brief Name of the active law. */
  std::string law_name(const ActiveLaw &law);
} // namespace torshear::dem

#endif
