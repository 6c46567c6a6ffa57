// Faults (issue "Outputs that never lie"): `merge` validates every input and stays small. A
// truncated or foreign summary.json is named with exit code 2 and no merged file is written
// (before, it became a row with every metric empty); one finished run of a sweep of 10^9 runs
// merges into small files (before: std::bad_alloc, exit 134).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/faults/fault_fixture.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;
using test::Has;
using test::ProcessResult;
using test::ReadWholeFile;

const std::string kSweep = UKEMI_TEST_SOURCE_DIR "/tests/sweep/small_push_sweep.fall";

class MergeFaultTest : public test::FaultFolderTest {
 protected:
  /// Runs the first `shards` of the test sweep's 12 runs (0.3 s each) into dir_/sweep.
  void RunShards(int shards) const {
    for (int k = 0; k < shards; ++k) {
      const ProcessResult r =
          Ukemi({"sweep", kSweep, "--set", "duration=0.3s", "--set", "push.1.start=0.05s",
                 "--quiet", "--shard", std::to_string(k) + "/12", "--out", Sweep()});
      ASSERT_TRUE(r.code == 0 || r.code == 1 || r.code == 2) << r.err;
    }
  }
  std::string Sweep() const { return (dir_ / "sweep").string(); }
  /// `merge` refuses the folder naming `file` and `what`, and writes no merged file.
  void Refused(const std::string& file, const std::string& what) const {
    const ProcessResult r = Ukemi({"merge", Sweep(), "--out", (dir_ / "merged").string()});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(Has(r.err, "ukemi: error: " + file + ": " + what));
    EXPECT_FALSE(fs::exists(dir_ / "merged" / "sweep.json"));
    EXPECT_FALSE(fs::exists(dir_ / "merged" / "sweep.csv"));
    EXPECT_FALSE(Has(r.out, "runs,")) << r.out;
  }
};

TEST_F(MergeFaultTest, TruncatedSummaryIsNamedNotMerged) {
  RunShards(3);
  const std::string summary = Sweep() + "/runs/2/summary.json";
  const std::string text = ReadWholeFile(summary);
  std::ofstream(summary, std::ios::trunc) << text.substr(0, text.size() / 3);
  Refused(summary, "truncated or not JSON (");
}

TEST_F(MergeFaultTest, SummaryOfAnotherRunIsNamedNotMerged) {
  RunShards(2);
  // A summary that is not JSON of a run at all, then one of another scenario.
  const std::string summary = Sweep() + "/runs/1/summary.json";
  std::ofstream(summary, std::ios::trunc) << "{\"hello\": \"world\"}\n";
  Refused(summary, "not a run summary (no \"scenario\")");
  nlohmann::json other = nlohmann::json::parse(ReadWholeFile(Sweep() + "/runs/0/summary.json"));
  other["scenario"] = "another scene";
  std::ofstream(summary, std::ios::trunc) << other.dump(2);
  Refused(summary,
          "the summary of another scenario ('another scene'; run.json's is 'small push "
          "sweep')");
}

TEST_F(MergeFaultTest, OneRunOfABillionMergesIntoSmallFiles) {
  const std::string scene = Write(
      "billion.fall", "include \"" UKEMI_TEST_SOURCE_DIR
                      "/scenes/common/hrp4like_standing.fall\"\n"
                      "scenario \"a billion pushes\"\n"
                      "push torso at (-0.1, 0, 0.2) m force (40, 0, 0) N at 0.05 s for 0.1 s\n"
                      "simulate 0.3 s\nexpect no joint limit hit\n"
                      "vary push.1.magnitude from 1 N to 1e9 N step 1 N\n");
  const ProcessResult s = Ukemi({"sweep", scene, "--max-runs", "1000000000", "--quiet", "--shard",
                                 "0/1000000000", "--out", Sweep()});
  ASSERT_TRUE(s.code == 0 || s.code == 1) << s.err;
  const ProcessResult m = Ukemi({"merge", Sweep()});
  EXPECT_EQ(m.code, 2) << m.err;  // Incomplete: every run but run 0 is missing.
  EXPECT_TRUE(Has(m.out, "sweep 'a billion pushes': 1 of 1000000000 runs, 1 passed, 0 failed"));
  EXPECT_TRUE(Has(m.err,
                  "the sweep is incomplete: 999999999 of 1000000000 runs missing: 1 to "
                  "999999999\n"));
  const nlohmann::json j = nlohmann::json::parse(ReadWholeFile(Sweep() + "/sweep.json"));
  EXPECT_EQ(j["missing_runs"], 999999999u);
  EXPECT_EQ(j["missing"], nlohmann::json::parse("[[1, 999999999]]"));
  EXPECT_EQ(j["results"].size(), 1u);
  const std::string junit = ReadWholeFile(Sweep() + "/junit.xml");
  EXPECT_TRUE(Has(junit, "<testsuites tests=\"2\" failures=\"0\" errors=\"1\">"));
  EXPECT_TRUE(Has(junit, "name=\"runs 1 to 999999999\""));
  EXPECT_LT(fs::file_size(Sweep() + "/junit.xml"), 4000u);
  EXPECT_LT(fs::file_size(Sweep() + "/sweep.json"), 20000u);
}

}  // namespace
}  // namespace ukemi
