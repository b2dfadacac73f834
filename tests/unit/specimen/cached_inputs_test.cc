// The record of the inputs that shape a cached specimen: a change of the
// FE membrane's entries invalidates a phase 3 built with it, and does not
// touch one built with the tethered membrane. (Before, the record held
// neither the membrane's kind nor the FE entries: a specimen confined by
// the tethered membrane was reused for a case asking for the FE one.)
#include "dem/specimen/cached_inputs.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace torshear;

namespace
{
  std::vector<std::string> changed(const dem::SpecimenParameters &a,
                                   const dem::SpecimenParameters &b,
                                   const unsigned int phase = 3)
  {
    const dem::DemParameters d;
    std::vector<std::string> names;
    for (const auto &x : differences(dem::specimen_inputs_record(d, a, phase),
                                     dem::specimen_inputs_record(d, b, phase)))
      names.push_back(x.entry + ": " + x.cached + " -> " + x.requested);
    return names;
  }
} // namespace

TEST(CachedInputs, TheMembraneKindIsRecorded)
{
  dem::SpecimenParameters tethered, fe;
  fe.membrane = dem::MembraneKind::fe;
  const auto d = changed(tethered, fe);
  ASSERT_FALSE(d.empty());
  EXPECT_NE(std::find(d.begin(), d.end(),
                      "specimen/phase 3/membrane: (absent) -> fe"),
            d.end());
  // Phase 2 does not depend on the membrane of phase 3.
  EXPECT_TRUE(changed(tethered, fe, 2).empty());
}

TEST(CachedInputs, AnFeMembraneEntryInvalidatesOnlyAnFeSpecimen)
{
  dem::SpecimenParameters a, b;
  a.membrane = b.membrane = dem::MembraneKind::fe;
  b.fe_membrane.thickness = 2.0e-4;
  b.fe_membrane.wrinkling = dem::MembraneWrinkling::none;
  const auto d = changed(a, b);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].rfind("specimen/phase 3/fe membrane/thickness: ", 0), 0u)
    << d[0];
  EXPECT_EQ(d[1], "specimen/phase 3/fe membrane/wrinkling: tension field -> "
                  "none");
  a.membrane = b.membrane = dem::MembraneKind::tethered;
  EXPECT_TRUE(changed(a, b).empty());
}
