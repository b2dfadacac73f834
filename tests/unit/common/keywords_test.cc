#include "common/keywords.h"

#include "common/errors.h"

#include <gtest/gtest.h>

#include <string>

namespace
{
  enum class Shade
  {
    light,
    dark
  };
  constexpr torshear::KeywordTable<Shade, 2> shade_keywords{
    {{Shade::light, "light"}, {Shade::dark, "very dark"}}};
} // namespace

// A typed option's keywords are written once: the Selection pattern, the
// enum of a keyword and the keyword of a value come from one table, and an
// unknown keyword names the entry, the value and the allowed ones.
TEST(Keywords, OneTableGivesPatternValueAndKeyword)
{
  using namespace torshear;
  EXPECT_EQ(selection_pattern(shade_keywords), "light|very dark");
  EXPECT_EQ(from_keyword(shade_keywords, "very dark", "look/shade"),
            Shade::dark);
  EXPECT_EQ(std::string(keyword_of(shade_keywords, Shade::light)), "light");
  try
    {
      from_keyword(shade_keywords, "dim", "look/shade");
      FAIL() << "no error for an unknown keyword";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find(
                  "'look/shade' = 'dim' is not one of light|very dark"),
                std::string::npos)
        << e.what();
    }
}
