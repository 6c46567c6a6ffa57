// Faults (issue "Outputs that never lie"): outputs that cannot be written. A full disk is an
// exit code 3 with the system's reason and nothing that says PASSED or complete; a run's folder
// is complete or absent, also after kill -9, and stale temporaries go with the next run; a
// second writer of the same folder is refused; unwritable places are found before anything is
// simulated; a sweep writes no time series with --no-timeseries and runs its failed runs again.
//
// The full and read-only disks are small tmpfs mounts made by the test (it runs as root in CI);
// where mounting is not allowed, those tests are skipped, saying so.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/faults/fault_fixture.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;
using test::ProcessResult;
using test::ReadWholeFile;

const std::string kSweep = UKEMI_TEST_SOURCE_DIR "/tests/sweep/small_push_sweep.fall";
const std::string kDrop = UKEMI_TEST_SOURCE_DIR "/scenes/drop_1m.fall";

class OutputFaultTest : public test::FaultFolderTest {
 protected:
  void TearDown() override {
    for (const fs::path& m : mounts_) umount2(m.c_str(), MNT_DETACH);
    test::FaultFolderTest::TearDown();
  }

  /// Mounts a tmpfs with `options` ("size=200k", "ro,size=64k") at dir_/name; false (and the
  /// reason in `why`) when this process may not mount.
  bool Mount(const std::string& name, const std::string& options, std::string& why) {
    const fs::path at = dir_ / name;
    fs::create_directories(at);
    if (mount("tmpfs", at.c_str(), "tmpfs", options.find("ro") == 0 ? MS_RDONLY : 0,
              options.c_str()) != 0) {
      why = "cannot mount a tmpfs (" + std::string(std::strerror(errno)) +
            "): needs root or CAP_SYS_ADMIN";
      return false;
    }
    mounts_.push_back(at);
    return true;
  }
  void Remount(const std::string& name, const std::string& options) {
    const fs::path at = dir_ / name;
    ASSERT_EQ(mount("tmpfs", at.c_str(), "tmpfs", MS_REMOUNT, options.c_str()), 0)
        << std::strerror(errno);
  }

  /// The test sweep shortened to 0.3 s, with `extra` arguments.
  static std::vector<std::string> Sweep(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"sweep",         kSweep,  "--set",
                                     "duration=0.3s", "--set", "push.1.start=0.05s"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  /// A scene that stands for `seconds` with 1 ms recording (a large timeseries.csv).
  std::string StandScene(const std::string& name, int seconds) const {
    const fs::path scene = dir_ / (name + ".fall");
    std::ofstream(scene) << "include \"" UKEMI_TEST_SOURCE_DIR
                            "/scenes/common/hrp4like_standing.fall\"\n"
                         << "scenario \"" << name << "\"\nsimulate " << seconds
                         << " s record every 1 ms\nexpect no joint limit hit\n";
    return scene.string();
  }
  std::vector<fs::path> mounts_;
};

/// Every entry of `dir`, by name.
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// --- 1. A full disk --------------------------------------------------------------------------

TEST_F(OutputFaultTest, FullDiskIsExit3WithTheReasonAndNothingSaysPassed) {
  std::string why;
  if (!Mount("full", "size=200k", why)) GTEST_SKIP() << why;
  const fs::path out = dir_ / "full" / "run";
  const ProcessResult r = Ukemi({"run", kDrop, "--out", out.string()});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("timeseries.csv"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("PASSED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("outputs not written"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("outputs: "), std::string::npos) << r.out;
  // Nothing in place: no summary.json that says complete or passed, no temporaries.
  EXPECT_FALSE(fs::exists(out)) << "left: " << ::testing::PrintToString(Entries(out));
  EXPECT_EQ(Entries(dir_ / "full"), std::vector<std::string>{});
}

TEST_F(OutputFaultTest, FullDiskJunitFileDoesNotCallTheRunPassed) {
  std::string why;
  if (!Mount("full", "size=200k", why)) GTEST_SKIP() << why;
  const fs::path junit = dir_ / "junit.xml";  // On the ordinary disk.
  const ProcessResult r =
      Ukemi({"run", kDrop, "--out", (dir_ / "full" / "run").string(), "--junit", junit.string()});
  EXPECT_EQ(r.code, 3) << r.err;
  const std::string xml = ReadWholeFile(junit);
  EXPECT_NE(xml.find("errors=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("No space left on device"), std::string::npos) << xml;
}

TEST_F(OutputFaultTest, FullDiskRemovesTheEarlierRunsFolder) {
  std::string why;
  if (!Mount("full", "size=200k", why)) GTEST_SKIP() << why;
  const fs::path out = dir_ / "full" / "run";
  // An earlier run that fitted (no --plots, a short scene recorded every 50 ms).
  const fs::path small = dir_ / "small.fall";
  std::ofstream(small) << "include \"" UKEMI_TEST_SOURCE_DIR
                          "/scenes/common/hrp4like_standing.fall\"\n"
                          "scenario \"small\"\nsimulate 0.2 s record every 50 ms\n"
                          "expect no joint limit hit\n";
  ASSERT_EQ(Ukemi({"run", small.string(), "--out", out.string()}).code, 0);
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const ProcessResult r = Ukemi({"run", kDrop, "--out", out.string()});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json")) << "the earlier run's summary stays as if it "
                                                    "were this run's";
  EXPECT_NE(r.err.find("were removed"), std::string::npos) << r.err;
}

// --- 2. A run's folder is complete or absent -----------------------------------------------

TEST_F(OutputFaultTest, ARunOverAFolderReplacesItAsAWhole) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(Ukemi({"run", StandScene("first", 1), "--out", out.string(), "--plots"}).code, 0);
  ASSERT_TRUE(fs::exists(out / "plot_imu.png"));
  ASSERT_EQ(Ukemi({"run", StandScene("second", 1), "--out", out.string()}).code, 0);
  // No plot of the first run beside the second run's files.
  EXPECT_EQ(Entries(out),
            (std::vector<std::string>{"junit.xml", "summary.json", "timeseries.csv"}));
  EXPECT_NE(ReadWholeFile(out / "summary.json").find("\"second\""), std::string::npos);
  EXPECT_EQ(Entries(dir_),
            (std::vector<std::string>{"first.fall", "run", "second.fall", "stderr", "stdout"}));
}

TEST_F(OutputFaultTest, AFolderThatIsNoRunsIsNotReplaced) {
  const fs::path out = dir_ / "mine";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine\n";
  const ProcessResult r = Ukemi({"run", kDrop, "--out", out.string()});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("notes.txt"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // Refused before simulating.
  EXPECT_EQ(Entries(out), std::vector<std::string>{"notes.txt"});
}

TEST_F(OutputFaultTest, KillNineWhileWritingLeavesNoMixedFolder) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(Ukemi({"run", StandScene("old", 1), "--out", out.string()}).code, 0);
  const std::string old_summary = ReadWholeFile(out / "summary.json");
  const std::string old_series = ReadWholeFile(out / "timeseries.csv");
  const std::string old_junit = ReadWholeFile(out / "junit.xml");

  // The new run is killed while it writes its time series (large: 8 s at 1 ms), i.e. after its
  // summary.json was written. Where that happens depends on the code: in the folder itself,
  // or in the folder's temporary beside it.
  const std::string scene = StandScene("new", 8);
  const pid_t pid = Start({"run", scene, "--out", out.string()});
  const std::string tmp = ".tmp." + std::to_string(pid);
  const fs::path in_place = out / ("timeseries.csv" + tmp);
  const fs::path staged = fs::path(out.string() + tmp) / ("timeseries.csv" + tmp);
  bool caught = false;
  int status = 0;
  while (!caught && waitpid(pid, &status, WNOHANG) == 0) {
    caught = fs::exists(in_place) || fs::exists(staged);
    if (!caught) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ASSERT_TRUE(caught) << "the run ended before it was seen writing its time series";
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  // The folder is the old run's, whole (the new one never got into place).
  EXPECT_EQ(ReadWholeFile(out / "summary.json"), old_summary);
  EXPECT_EQ(ReadWholeFile(out / "timeseries.csv"), old_series);
  EXPECT_EQ(ReadWholeFile(out / "junit.xml"), old_junit);
  EXPECT_EQ(Entries(out),
            (std::vector<std::string>{"junit.xml", "summary.json", "timeseries.csv"}));

  // The next run into the same place removes what the dead one left beside it.
  ASSERT_EQ(Ukemi({"run", StandScene("next", 1), "--out", out.string()}).code, 0);
  EXPECT_NE(ReadWholeFile(out / "summary.json").find("\"next\""), std::string::npos);
  EXPECT_EQ(Entries(dir_), (std::vector<std::string>{"new.fall", "next.fall", "old.fall", "run",
                                                     "stderr", "stdout"}));
}

// --- 3. One writer per folder ----------------------------------------------------------------

TEST_F(OutputFaultTest, ASecondWriterOfTheSameFolderIsRefused) {
  const fs::path out = dir_ / "run";
  const pid_t first = Start({"run", StandScene("long", 120), "--out", out.string()}, "_first");
  LetItSimulate(first);
  const ProcessResult second = Ukemi({"run", StandScene("short", 1), "--out", out.string()});
  EXPECT_EQ(second.code, 3) << second.err;
  EXPECT_NE(second.err.find("is being written by another process (pid " + std::to_string(first)),
            std::string::npos)
      << second.err;
  EXPECT_EQ(second.out, "");
  kill(first, SIGINT);
  EXPECT_EQ(Wait(first), 130);
  // The first run's outputs, marked incomplete; the lock is gone with it.
  const nlohmann::json summary = nlohmann::json::parse(ReadWholeFile(out / "summary.json"));
  EXPECT_EQ(summary["scenario"], "long");
  EXPECT_EQ(summary["complete"], false);
  EXPECT_FALSE(fs::exists(dir_ / "run.lock"));
}

TEST_F(OutputFaultTest, ASecondSweepOfTheSameShardIsRefused) {
  const fs::path out = dir_ / "sweep";
  const pid_t first = Start({"sweep", kSweep, "--jobs", "1", "--out", out.string()}, "_first");
  LetItSimulate(first);
  const ProcessResult second = Ukemi(Sweep({"--out", out.string()}));
  EXPECT_EQ(second.code, 3) << second.err;
  EXPECT_NE(second.err.find("is being written by another process"), std::string::npos)
      << second.err;
  kill(first, SIGINT);
  EXPECT_EQ(Wait(first), 130);
}

// --- 5. Unwritable places are found before simulating ---------------------------------------

TEST_F(OutputFaultTest, AnOutThroughAFileFailsBeforeSimulating) {
  std::ofstream(dir_ / "file") << "x\n";
  const std::string through = (dir_ / "file" / "out").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", kDrop, "--out", through},
        std::vector<std::string>{"run", kDrop, "--out", (dir_ / "ok").string(), "--junit",
                                 through + "/junit.xml"},
        std::vector<std::string>{"run", kDrop, "--out", through, "--plots"},
        std::vector<std::string>{"compare", kDrop, "--strategies", "stiff,zero", "--out",
                                 through}}) {
    const ProcessResult r = Ukemi(args);
    EXPECT_EQ(r.code, 3) << args[0] << " " << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << "simulated anyway: " << r.out;
  }
  EXPECT_FALSE(fs::exists(dir_ / "ok"));
}

TEST_F(OutputFaultTest, ASweepIntoAFileFailsBeforeSimulating) {
  std::ofstream(dir_ / "file") << "x\n";
  const ProcessResult r = Ukemi(Sweep({"--out", (dir_ / "file" / "sweep").string()}));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("run 0"), std::string::npos) << "simulated anyway: " << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(OutputFaultTest, AReadOnlyFolderFailsBeforeSimulating) {
  std::string why;
  if (!Mount("ro", "ro,size=64k", why)) GTEST_SKIP() << why;
  const std::string ro = (dir_ / "ro").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", kDrop, "--out", ro + "/run"},
        std::vector<std::string>{"run", kDrop, "--out", (dir_ / "ok").string(), "--junit",
                                 ro + "/junit.xml"},
        std::vector<std::string>{"compare", kDrop, "--strategies", "stiff,zero", "--out",
                                 ro + "/compare"},
        Sweep({"--out", ro + "/sweep"})}) {
    const ProcessResult r = Ukemi(args);
    EXPECT_EQ(r.code, 3) << args[0] << " " << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << "simulated anyway: " << r.out;
    EXPECT_EQ(r.err.find("run 0"), std::string::npos) << "simulated anyway: " << r.err;
  }
}

// --- 4. Sweeps -------------------------------------------------------------------------------

TEST_F(OutputFaultTest, NoTimeseriesWritesNoTimeSeries) {
  // A disk too small for one run's time series (about 600 KB) but not for the rest.
  std::string why;
  if (!Mount("small", "size=200k", why)) GTEST_SKIP() << why;
  const fs::path out = dir_ / "small" / "sweep";
  const ProcessResult r =
      Ukemi(Sweep({"--shard", "0/6", "--no-timeseries", "--out", out.string()}));
  EXPECT_EQ(r.code, 1) << r.err;  // Run 6 fails an expectation (1000 N); nothing else fails.
  EXPECT_EQ(r.err.find("error"), std::string::npos) << r.err;
  for (const char* run : {"0", "6"}) {
    EXPECT_EQ(Entries(out / "runs" / run),
              (std::vector<std::string>{"junit.xml", "run.json", "summary.json"}))
        << run;
  }
}

TEST_F(OutputFaultTest, ASweepRunsItsFailedRunsAgainOnResume) {
  std::string why;
  if (!Mount("small", "size=200k", why)) GTEST_SKIP() << why;
  const fs::path out = dir_ / "small" / "sweep";
  // Every run's time series is too large for the disk: both runs of the shard fail to write.
  const ProcessResult full = Ukemi(Sweep({"--shard", "0/6", "--out", out.string()}));
  EXPECT_EQ(full.code, 3) << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  Remount("small", "size=16m");
  const ProcessResult resumed = Ukemi(Sweep({"--shard", "0/6", "--out", out.string()}));
  EXPECT_EQ(resumed.code, 1) << resumed.err;  // Run 6 fails an expectation (1000 N).
  EXPECT_NE(resumed.out.find("2 in this shard, 2 to run"), std::string::npos) << resumed.out;
  for (const auto& [run, code] : {std::pair{"0", 0}, std::pair{"6", 1}}) {
    EXPECT_TRUE(fs::exists(out / "runs" / run / "timeseries.csv")) << run;
    const nlohmann::json record =
        nlohmann::json::parse(ReadWholeFile(out / "runs" / run / "run.json"));
    EXPECT_EQ(record["exit_code"], code) << run;
  }
}

TEST_F(OutputFaultTest, ASweepRunsARuntimeFailureAgainOnResume) {
  const fs::path out = dir_ / "sweep";
  ASSERT_EQ(Ukemi(Sweep({"--shard", "0/12", "--out", out.string()})).code, 0);
  // As a run that diverged would have left it.
  const fs::path record = out / "runs" / "0" / "run.json";
  nlohmann::json j = nlohmann::json::parse(ReadWholeFile(record));
  j["exit_code"] = 3;
  j["passed"] = false;
  std::ofstream(record) << j.dump(2);
  const ProcessResult resumed = Ukemi(Sweep({"--shard", "0/12", "--out", out.string()}));
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("1 in this shard, 1 to run"), std::string::npos) << resumed.out;
  EXPECT_EQ(nlohmann::json::parse(ReadWholeFile(record))["exit_code"], 0);
  // A conclusive run is kept.
  const ProcessResult again = Ukemi(Sweep({"--shard", "0/12", "--out", out.string()}));
  EXPECT_NE(again.out.find("(1 finished before), 0 to run"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace ukemi
