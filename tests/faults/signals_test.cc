// Faults (issue "Outputs that never lie"): SIGTERM (Slurm, CI runners, `timeout`) and SIGHUP (a
// closed terminal) end a run or a sweep as Ctrl-C does: the outputs are written and marked
// incomplete, a sweep keeps its shard file, and the exit code is 128 + the signal.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/faults/fault_fixture.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;
using test::ReadWholeFile;

class SignalTest : public test::FaultFolderTest {
 protected:
  /// A scene that stands for 120 s: still simulating when the signal comes.
  std::string LongScene() const {
    const fs::path scene = dir_ / "stand.fall";
    std::ofstream(scene) << "include \"" UKEMI_TEST_SOURCE_DIR
                            "/scenes/common/hrp4like_standing.fall\"\n"
                            "scenario \"long stand\"\nsimulate 120 s record every 20 ms\n"
                            "expect no joint limit hit\n";
    return scene.string();
  }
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
