// The process pool of the diagnosis's side-by-side runs: exit statuses,
// the environment it adds, logs appended, a program that cannot start.
#include "common/process_pool.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using torshear::ChildJob;
using torshear::run_process_pool;

namespace
{
  std::string slurp(const std::string &f)
  {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
} // namespace

TEST(ProcessPool, StatusEnvironmentAndLogs)
{
  const auto dir =
    std::filesystem::temp_directory_path() / "torshear_pool_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "a.log").string(), b = (dir / "b.log").string(),
                    c = (dir / "c.log").string();
  {
    std::ofstream(a) << "before\n"; // appended to, not replaced
  }
  const std::vector<ChildJob> jobs{
    {"a", {"/bin/sh", "-c", "echo threads=$OMP_NUM_THREADS; exit 0"}, a},
    {"b", {"/bin/sh", "-c", "echo to stderr >&2; exit 3"}, b},
    {"c", {(dir / "no_such_program").string()}, c},
    {"d", {"/bin/sh", "-c", "exit 0"}, (dir / "d.log").string()}};
  std::ostringstream log;
  const auto status =
    run_process_pool(jobs, 2, {{"OMP_NUM_THREADS", "1"}}, log);
  ASSERT_EQ(status.size(), 4u);
  EXPECT_EQ(status[0], 0);
  EXPECT_EQ(status[1], 3);
  EXPECT_NE(status[2], 0); // could not start: -1, or the shell's 127
  EXPECT_EQ(status[3], 0);
  EXPECT_EQ(slurp(a), "before\nthreads=1\n");
  EXPECT_EQ(slurp(b), "to stderr\n");
  EXPECT_NE(log.str().find("FAILED (exit 3"), std::string::npos) << log.str();
  std::filesystem::remove_all(dir);
}

TEST(ProcessPool, JobsWaitForTheRunTheyNeed)
{
  // b needs a (a screening run needs its baseline's specimen): it starts
  // only after a has written its file, although two slots are free; d needs
  // the failing c and is not started; e waits for itself and is not started
  const auto dir =
    std::filesystem::temp_directory_path() / "torshear_pool_after";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string flag = (dir / "a_done").string();
  std::vector<ChildJob> jobs{
    {"a",
     {"/bin/sh", "-c", "sleep 0.3; touch " + flag},
     (dir / "a.log").string()},
    {"b", {"/bin/sh", "-c", "test -e " + flag}, (dir / "b.log").string(), 0},
    {"c", {"/bin/sh", "-c", "exit 1"}, (dir / "c.log").string()},
    {"d", {"/bin/sh", "-c", "exit 0"}, (dir / "d.log").string(), 2},
    {"e", {"/bin/sh", "-c", "exit 0"}, (dir / "e.log").string(), 4}};
  std::ostringstream log;
  const auto status = run_process_pool(jobs, 2, {}, log);
  EXPECT_EQ(status[0], 0);
  EXPECT_EQ(status[1], 0) << "b started before a finished";
  EXPECT_EQ(status[2], 1);
  EXPECT_EQ(status[3], -1);
  EXPECT_EQ(status[4], -1);
  EXPECT_FALSE(std::filesystem::exists(dir / "d.log"));
  EXPECT_NE(log.str().find("d: not started"), std::string::npos) << log.str();
  std::filesystem::remove_all(dir);
}
