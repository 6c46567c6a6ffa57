// Faults (issue "Outputs that never lie"): the watchdog. A run still going after --timeout of
// wall time ends as a runtime failure (exit code 3) that names the simulated time it reached
// and the slowest part, with its outputs marked incomplete; before, a stalled run went on for
// as long as it took. A malformed --timeout is refused before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/faults/fault_fixture.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;
using test::Has;
using test::ProcessResult;
using test::ReadWholeFile;

const std::string kFront = UKEMI_TEST_SOURCE_DIR "/scenes/front_fall.fall";

class WatchdogTest : public test::FaultFolderTest {};

// 3 s of simulation cannot be done in 1 ms of wall time: the watchdog ends the run.
TEST_F(WatchdogTest, RunPastItsTimeoutIsARuntimeFailureThatSaysWhereItWas) {
  const fs::path out = dir_ / "run";
  const ProcessResult r = Ukemi({"run", kFront, "--timeout", "1ms", "--out", out.string()});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(Has(r.err, "watchdog: still running after 0.001 s of wall time (the timeout), "));
  EXPECT_TRUE(Has(r.err, " s of 3 s simulated; the slowest part was "));
  EXPECT_FALSE(Has(r.out, "PASSED"));
  const nlohmann::json summary = nlohmann::json::parse(ReadWholeFile(out / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["passed"], false);
}

TEST_F(WatchdogTest, CompareAndSweepRunsHaveTheWatchdogToo) {
  const ProcessResult c = Ukemi({"compare", kFront, "--strategies", "none,stiff", "--timeout",
                                 "1ms", "--out", (dir_ / "compare").string()});
  EXPECT_EQ(c.code, 3) << c.err;
  EXPECT_TRUE(Has(c.err, "watchdog: still running after 0.001 s"));
  const ProcessResult s =
      Ukemi({"sweep", UKEMI_TEST_SOURCE_DIR "/tests/sweep/small_push_sweep.fall", "--shard", "0/12",
             "--timeout", "1ms", "--quiet", "--out", (dir_ / "sweep").string()});
  EXPECT_EQ(s.code, 3) << s.err;
  EXPECT_TRUE(Has(ReadWholeFile(dir_ / "sweep" / "runs" / "0" / "run.json"), "watchdog: still"));
}

TEST_F(WatchdogTest, ZeroMeansNoWatchdog) {
  const std::string scene = Write("stand.fall", "include \"" UKEMI_TEST_SOURCE_DIR
                                                "/scenes/common/hrp4like_standing.fall\"\n"
                                                "scenario \"stand\"\nsimulate 0.3 s\n"
                                                "expect no joint limit hit\n");
  const ProcessResult r = Ukemi({"run", scene, "--timeout", "0", "--out", (dir_ / "run").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(Has(r.out, "PASSED"));
}

TEST_F(WatchdogTest, MalformedTimeoutIsRefused) {
  for (const char* bad : {"abc", "-1s", "5 parsecs", "inf"}) {
    const ProcessResult r =
        Ukemi({"run", kFront, "--timeout", bad, "--out", (dir_ / "r").string()});
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_TRUE(Has(r.err, std::string("ukemi: error: --timeout must be a time >= 0 (\"90s\", "
                                       "\"500ms\"; 0: none), got '") +
                               bad + "'"));
    EXPECT_FALSE(fs::exists(dir_ / "r"));
  }
}

}  // namespace
}  // namespace ukemi
