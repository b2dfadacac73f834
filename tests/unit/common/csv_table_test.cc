#include "common/csv_table.h"

#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using torshear::CsvTable;
using torshear::InputError;

namespace
{
  /** The message of the InputError that parsing `text` throws, or "". */
  std::string parse_error(const std::string &text)
  {
    try
      {
        CsvTable::parse(text, "t.csv");
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }

  /** The message of the InputError that `f` throws, or "". */
  template <class F>
  std::string error_of(F &&f)
  {
    try
      {
        f();
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(CsvTable, ReadsNamedColumnsUnitsCommentsAndTrimmedCells)
{
  const CsvTable t = CsvTable::parse("# a comment\ntime, gamma ,tau\n"
                                     "# units: s,-,Pa\n0,1e-4, 2.5\n"
                                     "\n1e-3,-2e-4,3\n",
                                     "t.csv");
  ASSERT_EQ(t.n_rows(), 2u);
  EXPECT_EQ(t.columns()[1], "gamma");
  ASSERT_EQ(t.units().size(), 3u);
  EXPECT_EQ(t.units()[2], "Pa");
  EXPECT_EQ(t.number(0, "tau"), 2.5);
  EXPECT_EQ(t.number(1, t.column("gamma")), -2e-4);
  EXPECT_EQ(t.line_of(1), 6u);
  EXPECT_EQ(t.text(0, "gamma"), "1e-4");
  const auto time = t.numbers("time");
  EXPECT_EQ(time[1], 1e-3);
}

TEST(CsvTable, EveryFaultNamesFileLineAndColumn)
{
  EXPECT_NE(parse_error("a,b\r\n1,2\n").find("t.csv:1: a carriage return"),
            std::string::npos);
  EXPECT_NE(
    parse_error("a,b\n1,2,3\n").find("t.csv:2: 3 cells, the header names 2"),
    std::string::npos);
  EXPECT_NE(parse_error("a,b\n1\n").find("t.csv:2: 1 cells"),
            std::string::npos);
  EXPECT_NE(parse_error("a,a\n1,2\n").find("named twice"), std::string::npos);
  EXPECT_NE(parse_error(",b\n1,2\n").find("empty or named twice"),
            std::string::npos);
  EXPECT_NE(parse_error("# only comments\n").find("no header line"),
            std::string::npos);
  EXPECT_NE(parse_error("# units: s\na,b\n1,2\n").find("units line has 1"),
            std::string::npos);

  const CsvTable t = CsvTable::parse("a,b\n1,x\n2,\n3,nan\n", "t.csv");
  EXPECT_NE(error_of([&] {
              t.number(0, "b");
            }).find("t.csv:2: column 'b': 'x' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { t.number(1, "b"); }).find("t.csv:3: column 'b': ''"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              t.column("c");
            }).find("t.csv: no column 'c' (its columns: a,b)"),
            std::string::npos);
  EXPECT_TRUE(std::isnan(t.number(2, "b")));
  EXPECT_NE(error_of([&] {
              t.finite_number(2, t.column("b"));
            }).find("t.csv:4: column 'b': 'nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              CsvTable::read("no_such_table.csv");
            }).find("cannot open the table 'no_such_table.csv'"),
            std::string::npos);
}

TEST(CsvTable, WindowsLineEndsOnlyWhereAllowed)
{
  const std::string text = "a,b\r\n1,2\r\n";
  EXPECT_NE(parse_error(text).find("carriage return"), std::string::npos);
  const CsvTable t =
    CsvTable::parse(text, "t.csv", CsvTable::LineEnds::crlf_allowed);
  EXPECT_EQ(t.number(0, "b"), 2.0);
  EXPECT_NE(error_of([] {
              CsvTable::parse("a,b\n1\r,2\n", "t.csv",
                              CsvTable::LineEnds::crlf_allowed);
            }).find("t.csv:2: a carriage return"),
            std::string::npos);
}
