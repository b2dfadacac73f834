// The end of a specimen's preparation read from its last stage's
// stage.csv, as the preparation writes it (a row copied from a built
// 640-bead specimen that did not come to rest at 200 kPa).
#include "common/errors.h"
#include "dem/specimen/stage_record.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace torshear;
namespace fs = std::filesystem;

namespace
{
  const char *header =
    "# stage,simulated time [s],...\n"
    "stage,time,steps,wall_seconds,at_rest,rms_speed,particles,soil,height,"
    "void_ratio,void_ratio_core,coordination,strip_mean_stress,cap_force_soil,"
    "cap_force_membrane,membrane_force_soil,membrane_force_membrane,"
    "lateral_pressure\n";

  std::string specimen(const std::string &name, const std::string &row)
  {
    const fs::path dir = fs::temp_directory_path() / ("specimen_end_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir / "phase3");
    std::ofstream(dir / "phase3" / "stage.csv") << header << row;
    return dir.string();
  }
} // namespace

TEST(SpecimenEnd, ReadsWhetherTheLastStageCameToRest)
{
  const auto moving = dem::specimen_end(
    specimen("moving",
             "phase3,0.0400002,133334,147.965,0,3.62567,5548,640,0.0509671,"
             "0.673162,1.26128,1.23438,141546,21.8582,76.3841,720.374,134.313,"
             "173058\n"));
  EXPECT_TRUE(moving.found);
  EXPECT_EQ(moving.stage, "phase3");
  EXPECT_FALSE(moving.at_rest);
  EXPECT_DOUBLE_EQ(moving.rms_speed, 3.62567);
  EXPECT_DOUBLE_EQ(moving.time, 0.0400002);

  const auto still = dem::specimen_end(
    specimen("still",
             "phase3,0.0200001,66667,131.804,1,0.00059362,5548,640,0.0526015,"
             "0.726816,0.675176,4.59687,88414.9,38.0843,11.6271,398.92,9.88033,"
             "95834\n"));
  EXPECT_TRUE(still.found);
  EXPECT_TRUE(still.at_rest);
}

// An earlier stage that did not come to rest is the finding, though the
// last one did (a build accepted with --accept-not-at-rest).
TEST(SpecimenEnd, AnEarlierStageStillMovingIsTheFinding)
{
  const std::string dir =
    specimen("earlier",
             "phase3,0.0200001,66667,131.804,1,0.00059362,5548,640,0.0526015,"
             "0.726816,0.675176,4.59687,88414.9,38.0843,11.6271,398.92,9.88033,"
             "95834\n");
  fs::create_directories(fs::path(dir) / "phase2_seating");
  std::ofstream(fs::path(dir) / "phase2_seating" / "stage.csv")
    << header
    << "phase2_seating,0.0200001,66667,20.5,0,0.0123,651,300,0.0531,0.73,"
       "0.68,4.1,90000,38.1,0,0,0,nan\n";
  const auto e = dem::specimen_end(dir);
  EXPECT_TRUE(e.found);
  EXPECT_EQ(e.stage, "phase2_seating");
  EXPECT_FALSE(e.at_rest);
  EXPECT_DOUBLE_EQ(e.rms_speed, 0.0123);
}

TEST(SpecimenEnd, NoRecordIsNotAFinding)
{
  const fs::path dir = fs::temp_directory_path() / "specimen_end_none";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_FALSE(dem::specimen_end(dir.string()).found);
}

TEST(SpecimenEnd, AMalformedRowIsAnErrorNamingTheFile)
{
  const std::string dir = specimen("bad", "phase3,soon,1,1,yes,fast\n");
  try
    {
      dem::specimen_end(dir);
      FAIL() << "no error for a malformed stage.csv";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("stage.csv"), std::string::npos)
        << e.what();
    }
}

// The record read from a stage.csv of a built specimen (precision 6) is
// written back to the same bytes, so the report and the gap read what the
// preparation wrote, by name.
TEST(StageRecord, ReadAndWrittenBackByteForByte)
{
  const std::string row =
    "phase3,0.0200001,66667,131.804,1,0.00059362,5548,640,0.0526015,"
    "0.726816,0.675176,4.59687,88414.9,38.0843,11.6271,398.92,9.88033,"
    "95834\n";
  const std::string dir = specimen("round_trip", row);
  const std::string file = dir + "/phase3/stage.csv";
  const dem::StageRecord s = dem::read_stage_record(file);
  EXPECT_EQ(s.steps, 66667u);
  EXPECT_EQ(s.particles, 5548u);
  EXPECT_DOUBLE_EQ(s.lateral_pressure, 95834.0);
  const std::string written = dem::stage_record_csv(s);
  EXPECT_EQ(written.substr(written.size() - row.size()), row);
}

TEST(StageRecord, AMissingColumnIsNamed)
{
  const fs::path dir = fs::temp_directory_path() / "stage_record_missing";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "stage.csv") << "stage,time\nphase3,0.1\n";
  try
    {
      dem::read_stage_record((dir / "stage.csv").string());
      FAIL() << "no error for a missing column";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("no column 'steps'"),
                std::string::npos)
        << e.what();
    }
}
