#include "common/csv_writer.h"

#include "common/csv_table.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

using torshear::CsvTable;
using torshear::CsvWriter;

namespace
{
  std::string contents(const std::string &file)
  {
    std::ifstream in(file);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  std::string scratch(const std::string &name)
  {
    const auto dir = std::filesystem::temp_directory_path() / "csv_writer_test";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
  }
} // namespace

TEST(CsvWriter, WritesCommentUnitsHeaderAndRowsAsTheReaderReadsThem)
{
  const std::string file = scratch("table.csv");
  {
    CsvWriter w(file, "two lines\nof comment", {"t", "theta", "label"}, 4,
                {"s", "rad", "-"});
    w.row(0.0, 1.0 / 3.0, "a");
    w.row(2.5, 12345.678, "b");
    w.close();
  }
  EXPECT_EQ(contents(file), "# two lines\n# of comment\n# units: s,rad,-\n"
                            "t,theta,label\n0,0.3333,a\n2.5,1.235e+04,b\n");
  const CsvTable t = CsvTable::read(file);
  EXPECT_EQ(t.n_rows(), 2u);
  EXPECT_EQ(t.units()[1], "rad");
  EXPECT_DOUBLE_EQ(t.number(1, "theta"), 12350.0);
}

TEST(CsvWriter, RaggedRowIsRefusedNamingFileRowAndCounts)
{
  const std::string file = scratch("ragged.csv");
  CsvWriter w(file, "", {"a", "b"});
  w.row(1, 2);
  try
    {
      w.row(1, 2, 3);
      FAIL() << "a ragged row was written";
    }
  catch (const std::logic_error &e)
    {
      const std::string m = e.what();
      EXPECT_NE(m.find("ragged.csv"), std::string::npos) << m;
      EXPECT_NE(m.find("row 2 has 3 cells for 2 columns"), std::string::npos)
        << m;
    }
}

TEST(CsvWriter, NothingUnderTheNameUntilClosedAndTheOldTableSurvivesAFailure)
{
  const std::string file = scratch("kept.csv");
  std::filesystem::remove(file);
  {
    CsvWriter w(file, "", {"x"});
    w.row(1);
    EXPECT_FALSE(std::filesystem::exists(file)); // only the .part file
  }                                              // destructor closes
  EXPECT_EQ(contents(file), "x\n1\n");
  try
    {
      CsvWriter w(file, "", {"x"});
      w.row(2);
      throw std::runtime_error("the run fails half-way");
    }
  catch (const std::runtime_error &)
    {}
  EXPECT_EQ(contents(file), "x\n1\n");
  EXPECT_FALSE(std::filesystem::exists(file + ".part"));
}

TEST(CsvWriter, RowOfNumbersUsesThePrecision)
{
  const std::string file = scratch("numbers.csv");
  CsvWriter w(file, "", {"a", "b"}, 8);
  w.row_of({1.0 / 3.0, 2.0});
  w.close();
  EXPECT_EQ(contents(file), "a,b\n0.33333333,2\n");
}
