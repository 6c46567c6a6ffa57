// Faults (issue "Outputs that never lie"): SIGTERM (Slurm, CI runners, `timeout`) and SIGHUP (a
// closed terminal) end a run or a sweep as Ctrl-C does: the outputs are written and marked
// incomplete, a sweep keeps its shard file, and the exit code is 128 + the signal.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/common/process_output.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;
using test::ReadWholeFile;

class SignalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ukemi_signals_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Starts `ukemi ARGS` with its output to files in the test folder.
  pid_t Start(const std::vector<std::string>& args) const {
    const std::string out = (dir_ / "stdout").string(), err = (dir_ / "stderr").string();
    const pid_t pid = fork();
    if (pid == 0) {
      dup2(open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 1);
      dup2(open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 2);
      std::vector<char*> argv = {const_cast<char*>(UKEMI_EXE)};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(UKEMI_EXE, argv.data());
      _exit(127);
    }
    return pid;
  }
  /// Waits for `path` to exist (at most 120 s).
  static void WaitFor(const fs::path& path) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!fs::exists(path) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  /// Sends `sig` and returns the exit status (−1: did not exit normally).
  static int Stop(pid_t pid, int sig) {
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  /// A scene that stands for 120 s: still simulating when the signal comes.
  std::string LongScene() const {
    const fs::path scene = dir_ / "stand.fall";
    std::ofstream(scene) << "include \"" UKEMI_TEST_SOURCE_DIR
                            "/scenes/common/hrp4like_standing.fall\"\n"
                            "scenario \"long stand\"\nsimulate 120 s record every 20 ms\n"
                            "expect no joint limit hit\n";
    return scene.string();
  }
  /// Waits until the process catches SIGTERM (its handlers are installed once the scenes are
  /// loaded, /proc/PID/status SigCgt; at most 20 s, then the signal goes anyway), then lets the
  /// simulation start.
  static void LetItSimulate(pid_t pid) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
      std::istringstream status(ReadWholeFile("/proc/" + std::to_string(pid) + "/status"));
      std::string line;
      unsigned long long caught = 0;
      while (std::getline(status, line))
        if (line.rfind("SigCgt:", 0) == 0) caught = std::stoull(line.substr(7), nullptr, 16);
      if (caught & (1ULL << (SIGTERM - 1))) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  }

  fs::path dir_;
};

void ExpectIncompleteRun(const fs::path& out, const std::string& err) {
  ASSERT_TRUE(fs::exists(out / "summary.json")) << err;
  const nlohmann::json summary = nlohmann::json::parse(ReadWholeFile(out / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["passed"], false);
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  EXPECT_NE(err.find("interrupted at t = "), std::string::npos) << err;
}

TEST_F(SignalTest, SigtermEndsARunLikeCtrlC) {
  const fs::path out = dir_ / "run";
  const pid_t pid = Start({"run", LongScene(), "--out", out.string()});
  LetItSimulate(pid);
  EXPECT_EQ(Stop(pid, SIGTERM), 128 + SIGTERM);
  ExpectIncompleteRun(out, ReadWholeFile(dir_ / "stderr"));
}

TEST_F(SignalTest, SighupEndsARunLikeCtrlC) {
  const fs::path out = dir_ / "run";
  const pid_t pid = Start({"run", LongScene(), "--out", out.string()});
  LetItSimulate(pid);
  EXPECT_EQ(Stop(pid, SIGHUP), 128 + SIGHUP);
  ExpectIncompleteRun(out, ReadWholeFile(dir_ / "stderr"));
}

TEST_F(SignalTest, CtrlCStillExits130) {
  const fs::path out = dir_ / "run";
  const pid_t pid = Start({"run", LongScene(), "--out", out.string()});
  LetItSimulate(pid);
  EXPECT_EQ(Stop(pid, SIGINT), 130);
  ExpectIncompleteRun(out, ReadWholeFile(dir_ / "stderr"));
}

TEST_F(SignalTest, SigtermKeepsASweepsShardFile) {
  const fs::path out = dir_ / "sweep";
  const pid_t pid =
      Start({"sweep", UKEMI_TEST_SOURCE_DIR "/tests/sweep/small_push_sweep.fall", "--set",
             "duration=0.3s", "--set", "push.1.start=0.05s", "--jobs", "1", "--out", out.string()});
  WaitFor(out / "runs" / "1" / "run.json");  // Two runs finished.
  EXPECT_EQ(Stop(pid, SIGTERM), 128 + SIGTERM);
  const std::string shard = ReadWholeFile(out / "shard-0-of-1.json");
  EXPECT_NE(shard.find("\"complete\": false"), std::string::npos) << shard;
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));
}

}  // namespace
}  // namespace ukemi
