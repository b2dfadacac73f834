#include "common/inputs_record.h"

#include "common/default_text.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <string>

using torshear::InputsRecord;

// Values are written exactly: a double survives text and back bit for bit,
// so that 100e3 and 1e5 are the same entry and 0.1 + 0.2 is not 0.3.
TEST(InputsRecord, TextRoundTripIsExact)
{
  InputsRecord r;
  r.add("specimen/confining pressure", 100e3);
  r.add("a/sum", 0.1 + 0.2);
  r.add("a/list", std::vector<double>{1e-4, 4e-4});
  r.add("a/count", 16u);
  r.add("a/flag", true);
  r.add("a/name", std::string("glass\nbeads"));
  const InputsRecord back = InputsRecord::parse(r.text(), "test");
  EXPECT_TRUE(torshear::differences(r, back).empty());
  EXPECT_EQ(back.entries().at("specimen/confining pressure"), "100000");
  EXPECT_EQ(back.entries().at("a/sum"), "0.30000000000000004");
  EXPECT_EQ(back.entries().at("a/name"), "glass\\nbeads");
  InputsRecord same;
  same.add("x", 1e5);
  InputsRecord other;
  other.add("x", 100e3);
  EXPECT_TRUE(torshear::differences(same, other).empty());
}

// Every differing entry is named with both values, entries on one side
// only as "(absent)", in path order.
TEST(InputsRecord, DifferencesNameEntryAndBothValues)
{
  InputsRecord cached, requested;
  cached.add("specimen/confining pressure", 100e3);
  cached.add("dem/materials/material 0/friction", 0.2);
  cached.add("torsional test/cycles", 2u);
  requested.add("specimen/confining pressure", 150e3);
  requested.add("dem/materials/material 0/friction", 0.2);
  requested.add("torsional test/record interval", 2e-5);
  const auto d = torshear::differences(cached, requested);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].entry, "specimen/confining pressure");
  EXPECT_EQ(d[0].cached, "100000");
  EXPECT_EQ(d[0].requested, "150000");
  EXPECT_EQ(d[1].entry, "torsional test/cycles");
  EXPECT_EQ(d[1].requested, "(absent)");
  EXPECT_EQ(d[2].cached, "(absent)");
  const std::string text = torshear::describe(d, 2);
  EXPECT_NE(text.find("specimen/confining pressure: 100000 -> 150000"),
            std::string::npos);
  EXPECT_NE(text.find("and 1 more"), std::string::npos);
}

// A damaged record is an input error naming where and the line.
TEST(InputsRecord, DamagedRecordIsNamed)
{
  try
    {
      InputsRecord::parse("a = 1\nno separator\n", "phase3.h5");
      FAIL() << "no error";
    }
  catch (const torshear::InputError &e)
    {
      const std::string m = e.what();
      EXPECT_NE(m.find("phase3.h5, inputs record line 2"), std::string::npos);
    }
  EXPECT_THROW(InputsRecord::parse("a = 1\na = 2\n", "f"),
               torshear::InputError);
}

// A default is declared from the struct's value: the text reads back to the
// same double, whole numbers as integers.
TEST(DefaultText, ShortestTextThatReadsBack)
{
  EXPECT_EQ(torshear::default_text(2500.0), "2500");
  EXPECT_EQ(torshear::default_text(-9.81), "-9.81");
  EXPECT_EQ(torshear::default_text(23.5e-3), "0.0235");
  EXPECT_EQ(torshear::default_text(63e9), "6.3e+10");
  EXPECT_EQ(torshear::default_text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(torshear::default_text(std::vector<double>{0, 0, -9.81}),
            "0, 0, -9.81");
  EXPECT_EQ(torshear::default_text(true), "true");
}
