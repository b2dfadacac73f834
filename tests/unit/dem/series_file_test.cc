#include "dem/series_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace
{
  std::string read(const std::string &file)
  {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
} // namespace

// On a restart from a checkpoint at t = 0.028000200000051 the rows after it
// and a row cut by the kill go, the row written at the checkpoint's own
// time stays although its time, printed to 12 digits, is above it (found
// by the kill-and-resume ctest: that row was lost).
TEST(SeriesFile, RestartKeepsTheRowAtTheCheckpointTime)
{
  const std::string file = "series_file_test.csv";
  const double t_checkpoint = 0.028000200000051;
  {
    std::ofstream f;
    torshear::dem::open_series(f, file, "# units\ntime,value\n", false, 0.0);
    f << 0.0275 << ",1\n" << t_checkpoint << ",2\n" << 0.0285 << ",3\n0.029";
  }
  EXPECT_NE(read(file).find("0.0280002000001,2"), std::string::npos);
  torshear::dem::truncate_series(file, t_checkpoint);
  EXPECT_EQ(read(file), "# units\ntime,value\n0.0275,1\n0.0280002000001,2\n");
  std::remove(file.c_str());
}
