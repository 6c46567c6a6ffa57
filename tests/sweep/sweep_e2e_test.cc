// `ukemi sweep` and `ukemi merge` end to end, on tests/sweep/small_push_sweep.fall shortened to
// 0.3 s (12 runs, about 3 s of CPU): sharded through GNU parallel == unsharded, resume after
// SIGINT, refusing mixed sweeps, missing runs, `ukemi check`'s run count.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/common/process_output.h"

namespace {
namespace fs = std::filesystem;

using Result = ukemi::test::ProcessResult;
using ukemi::test::ReadWholeFile;
using ukemi::test::ShellQuote;

const std::string kScene = UKEMI_TEST_SOURCE_DIR "/tests/sweep/small_push_sweep.fall";
const std::vector<std::string> kShort = {"--set", "duration=0.3s", "--set", "push.1.start=0.05s"};

class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("ukemi_sweep_e2e_" + std::to_string(getpid())) /
           info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs a shell command line, capturing stdout and stderr.
  Result Shell(const std::string& command) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const int status = std::system(
        (command + " >" + ShellQuote(out.string()) + " 2>" + ShellQuote(err.string()) + " </dev/null")
            .c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = ReadWholeFile(out);
    r.err = ReadWholeFile(err);
    return r;
  }
  static std::string Command(const std::vector<std::string>& args) {
    std::string command = ShellQuote(UKEMI_EXE);
    for (const std::string& a : args) command += " " + ShellQuote(a);
    return command;
  }
  Result Ukemi(const std::vector<std::string>& args) const { return Shell(Command(args)); }
  /// `ukemi sweep` of the short test sweep with `extra` arguments.
  std::vector<std::string> Sweep(const std::vector<std::string>& extra) const {
    std::vector<std::string> args = {"sweep", kScene};
    args.insert(args.end(), kShort.begin(), kShort.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(SweepTest, ShardedThroughGnuParallelEqualsUnsharded) {
  const Result whole = Ukemi(Sweep({"--jobs", "2", "--out", Path("whole")}));
  ASSERT_EQ(whole.code, 1) << whole.err;  // Some runs fail their IMU expectation.
  EXPECT_NE(whole.out.find("sweep 'small push sweep': 12 of 12 runs, 4 passed, 8 failed"),
            std::string::npos)
      << whole.out;
  EXPECT_NE(whole.out.find("push 1 toward 90 deg: passed up to 600 N, failed from 1000 N"),
            std::string::npos)
      << whole.out;
  for (const char* f : {"sweep.csv", "sweep.json", "junit.xml", "map_passed.png",
                        "map_imu_peak_mps2.png", "shard-0-of-1.json", "runs/11/summary.json",
                        "runs/11/timeseries.csv", "runs/11/junit.xml", "runs/11/run.json"})
    EXPECT_TRUE(fs::exists(dir_ / "whole" / f)) << f;

  // The same sweep as 4 shards, 2 at a time, through GNU parallel; then merged.
  std::string shard = Command(Sweep({"--quiet", "--shard", "{}/4", "--out", Path("shard{}")}));
  const Result parallel = Shell("parallel --halt never -j 2 " + shard + " ::: 0 1 2 3");
  EXPECT_EQ(parallel.code, 4) << parallel.err;  // Every shard holds a failing run: 4 exit 1.
  for (int k = 0; k < 4; ++k) {
    const std::string status =
        ReadWholeFile(dir_ / ("shard" + std::to_string(k)) / ("shard-" + std::to_string(k) + "-of-4.json"));
    EXPECT_NE(status.find("\"complete\": true"), std::string::npos) << status;
    EXPECT_FALSE(fs::exists(dir_ / ("shard" + std::to_string(k)) / "sweep.csv"));
  }
  const Result merge = Ukemi({"merge", Path("shard0"), Path("shard1"), Path("shard2"),
                              Path("shard3"), "--out", Path("merged")});
  EXPECT_EQ(merge.code, 1) << merge.err;
  const std::string csv = ReadWholeFile(dir_ / "whole" / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  EXPECT_EQ(ReadWholeFile(dir_ / "merged" / "sweep.csv"), csv);

  const nlohmann::json j = nlohmann::json::parse(ReadWholeFile(dir_ / "merged" / "sweep.json"));
  EXPECT_EQ(j["runs"], 12);
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["passed"], 4);
  EXPECT_EQ(j["results"][4]["values"]["push.1.direction"], "90 deg");
  EXPECT_EQ(j["results"][4]["values"]["push.1.magnitude"], "600 N");
  EXPECT_EQ(j["push_boundaries"][0]["max_passed_N"], 200.0);
  const std::string junit = ReadWholeFile(dir_ / "merged" / "junit.xml");
  EXPECT_NE(junit.find("<testsuites tests=\"12\" failures=\"8\" errors=\"0\">"), std::string::npos);
}

TEST_F(SweepTest, ResumesAfterCtrlC) {
  const std::vector<std::string> args = Sweep({"--jobs", "1", "--out", Path("s")});
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    std::vector<char*> argv = {const_cast<char*>(UKEMI_EXE)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(UKEMI_EXE, argv.data());
    _exit(127);
  }
  // Ctrl-C once three runs are finished (the fourth is then running or about to start).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(dir_ / "s" / "runs" / "2" / "run.json") &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(dir_ / "s" / "sweep.csv"));
  const std::string shard = ReadWholeFile(dir_ / "s" / "shard-0-of-1.json");
  EXPECT_NE(shard.find("\"complete\": false"), std::string::npos) << shard;
  size_t finished = 0;
  for (int i = 0; i < 12; ++i) {
    const fs::path run = dir_ / "s" / "runs" / std::to_string(i);
    if (!fs::exists(run / "run.json")) continue;
    ++finished;
    const nlohmann::json summary = nlohmann::json::parse(ReadWholeFile(run / "summary.json"));
    EXPECT_EQ(summary["complete"], true) << run;  // Finished runs are intact.
  }
  EXPECT_GE(finished, 3u);
  EXPECT_LT(finished, 12u);
  const auto first_record = fs::last_write_time(dir_ / "s" / "runs" / "0" / "run.json");

  const Result resumed = Ukemi(args);
  EXPECT_EQ(resumed.code, 1) << resumed.err;
  EXPECT_NE(resumed.out.find("(" + std::to_string(finished) + " finished before), " +
                             std::to_string(12 - finished) + " to run"),
            std::string::npos)
      << resumed.out;
  EXPECT_EQ(fs::last_write_time(dir_ / "s" / "runs" / "0" / "run.json"), first_record);
  const Result fresh = Ukemi(Sweep({"--jobs", "2", "--quiet", "--out", Path("fresh")}));
  EXPECT_EQ(fresh.code, 1) << fresh.err;
  EXPECT_EQ(ReadWholeFile(dir_ / "s" / "sweep.csv"), ReadWholeFile(dir_ / "fresh" / "sweep.csv"));
  EXPECT_NE(ReadWholeFile(dir_ / "s" / "shard-0-of-1.json").find("\"complete\": true"), std::string::npos);
}

TEST_F(SweepTest, MergeRefusesMixedSweepsAndReportsMissingRuns) {
  // One run each (shard 0/12 and 1/12) of two sweeps that differ in a --set.
  ASSERT_EQ(Ukemi(Sweep({"--quiet", "--shard", "0/12", "--out", Path("a")})).code, 0);
  const Result b = Ukemi({"sweep", kScene, "--set", "duration=0.25s", "--set", "push.1.start=0.05s",
                          "--quiet", "--shard", "1/12", "--out", Path("b")});
  ASSERT_EQ(b.code, 0) << b.err;
  const Result mixed = Ukemi({"merge", Path("a"), Path("b")});
  EXPECT_EQ(mixed.code, 2);
  EXPECT_NE(mixed.err.find("ukemi: error: refusing to merge different sweeps: " + Path("b") +
                           "/runs/1/run.json is of sweep"),
            std::string::npos)
      << mixed.err;

  const Result missing = Ukemi({"merge", Path("a")});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("sweep 'small push sweep': 1 of 12 runs, 1 passed, 0 failed"),
            std::string::npos)
      << missing.out;
  EXPECT_NE(missing.err.find("the sweep is incomplete: 11 of 12 runs missing: 1 to 11\n"),
            std::string::npos)
      << missing.err;
  const nlohmann::json j = nlohmann::json::parse(ReadWholeFile(dir_ / "a" / "sweep.json"));
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["missing_runs"], 11);
  EXPECT_EQ(j["missing"], nlohmann::json::parse("[[1, 11]]"));

  // The folder of one sweep does not take the runs of another.
  const Result other =
      Ukemi({"sweep", kScene, "--set", "duration=0.25s", "--set", "push.1.start=0.05s", "--quiet",
             "--shard", "0/12", "--out", Path("a")});
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("holds a run of another sweep"), std::string::npos) << other.err;
}

TEST_F(SweepTest, CheckPrintsTheRunCountAndVaryOnTheCommandLine) {
  const Result check = Ukemi({"check", kScene, "--set", "duration=0.3s", "--set",
                              "push.1.start=0.05s", "--vary", "ground.friction in {0.6, 0.8}"});
  EXPECT_EQ(check.code, 0) << check.err;
  EXPECT_EQ(check.out, "ok: " + kScene +
                           " (small push sweep, strategy stiff, 24 runs)\n"
                           "  armature: 30 of 30 joints from rotor_inertia.txt\n");
  // The last run's push start (2.95 s) ends after the 3 s simulation: check says so up front.
  const Result late = Ukemi({"check", kScene, "--vary", "push.1.start in {0.5 s, 2.95 s}"});
  EXPECT_EQ(late.code, 2);
  EXPECT_NE(late.err.find(kScene + ": error: run 23 of the sweep (push.1.magnitude=1400 N, "
                                   "push.1.direction=180 deg, push.1.start=2.95 s) is invalid:"),
            std::string::npos)
      << late.err;
}

TEST_F(SweepTest, NothingToSweepAndBadShard) {
  const std::string plain = UKEMI_TEST_SOURCE_DIR "/tests/sweep/small_push_plain.fall";
  const Result none = Ukemi({"sweep", plain, "--out", Path("x")});
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("error: nothing to sweep: the scenario has no 'vary' line"),
            std::string::npos)
      << none.err;
  const Result shard = Ukemi(Sweep({"--shard", "4/4"}));
  EXPECT_EQ(shard.code, 2);
  EXPECT_NE(shard.err.find("--shard expects K/N with 0 <= K < N (e.g. 3/100), got '4/4'"),
            std::string::npos);
  // --vary alone makes a plain scene a sweep: 2 runs, one in shard 1/2.
  const Result vary = Ukemi({"sweep", plain, "--set", "duration=0.3s", "--set",
                             "push.1.start=0.05s", "--vary", "push.1.magnitude in {40 N, 80 N}",
                             "--shard", "1/2", "--no-timeseries", "--out", Path("v")});
  EXPECT_EQ(vary.code, 0) << vary.err;
  EXPECT_TRUE(fs::exists(dir_ / "v" / "runs" / "1" / "run.json"));
  EXPECT_TRUE(fs::exists(dir_ / "v" / "runs" / "1" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "v" / "runs" / "1" / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "v" / "runs" / "0"));
}

}  // namespace
