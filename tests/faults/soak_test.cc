// Faults (issue "Outputs that never lie"): the random-fall soak. A seeded sweep of 30 pushes of
// pseudo-random magnitude and direction on hrp4like and on JVRC-1 (tests/faults/soak_*.fall),
// under the stiff fall controller: no run crashes or fails at runtime, every run is complete,
// and no summary holds a NaN or an infinity (nlohmann writes them as null: a metric that should
// be a number and is null is one; the text is also searched for nan/inf written as text).
#include <gtest/gtest.h>

#include <filesystem>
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

/// A metric that is null (how nlohmann writes a NaN or an infinity) where it must be a number.
/// Always numbers: the IMU peaks, the joint and torque figures, the final CoM speed, the tick
/// and QP counts. Numbers once the fall is detected: the fall type and the QP solve times; once
/// a first impact happened, its peak force, the last impact and the CoM's rise after it. The
/// others (the time at rest, the least singularity angle, ...) are null when the run never
/// reached what they measure.
std::string NullWhereANumberIsDue(const nlohmann::json& metrics) {
  std::vector<std::string> due = {"imu_peak_mps2",    "imu_peak_z_mps2",     "joint_limit_hits",
                                  "max_torque_ratio", "final_com_speed_mps", "control_ticks",
                                  "qp_solves",        "qp_failures",         "realtime_factor",
                                  "controller_time_s"};
  if (!metrics["fall_detected_s"].is_null())
    due.insert(due.end(), {"fall_type", "qp_solve_ms_median", "qp_solve_ms_max"});
  if (!metrics["first_impact_s"].is_null())
    due.insert(due.end(),
               {"first_impact_peak_force_n", "last_impact_s", "com_rise_after_last_impact_m"});
  std::string nulls;
  for (const std::string& key : due)
    if (!metrics.contains(key) || metrics[key].is_null()) nulls += " " + key;
  return nulls;
}

class SoakTest : public test::FaultFolderTest {
 protected:
  void Soak(const std::string& scene) const {
    const fs::path out = dir_ / "soak";
    const ProcessResult r =
        Ukemi({"sweep", UKEMI_TEST_SOURCE_DIR "/tests/faults/" + scene, "--jobs", "2",
               "--no-timeseries", "--quiet", "--out", out.string()});
    // 0 or 1: every run ended with a verdict (1: a sanity bound failed; the soak reports it).
    EXPECT_TRUE(r.code == 0 || r.code == 1) << r.code << "\n" << r.err;
    const nlohmann::json sweep = nlohmann::json::parse(ReadWholeFile(out / "sweep.json"));
    EXPECT_EQ(sweep["runs"], 30);
    EXPECT_EQ(sweep["finished"], 30);
    for (int i = 0; i < 30; ++i) {
      const fs::path run = out / "runs" / std::to_string(i);
      const std::string text = ReadWholeFile(run / "summary.json");
      ASSERT_FALSE(text.empty()) << "run " << i << " has no summary.json";
      for (const char* bad : {"nan", "NaN", "inf", "Infinity"})
        EXPECT_FALSE(Has(text, std::string(": ") + bad)) << "run " << i;
      const nlohmann::json s = nlohmann::json::parse(text);
      EXPECT_EQ(s["complete"], true) << "run " << i << ": " << ReadWholeFile(run / "run.json");
      EXPECT_EQ(NullWhereANumberIsDue(s["metrics"]), "") << "run " << i;
      EXPECT_EQ(s["sim_time_s"], 2.0) << "run " << i;
      for (const auto& e : s["expectations"])
        EXPECT_FALSE(e["measured"].is_null()) << "run " << i << ": " << e["text"];
      const nlohmann::json record = nlohmann::json::parse(ReadWholeFile(run / "run.json"));
      EXPECT_TRUE(record["exit_code"] == 0 || record["exit_code"] == 1)
          << "run " << i << ": " << record["messages"];
    }
  }
};

TEST_F(SoakTest, ThirtyRandomFallsOnHrp4like) { Soak("soak_hrp4like.fall"); }

TEST_F(SoakTest, ThirtyRandomFallsOnJvrc1) { Soak("soak_jvrc1.fall"); }

}  // namespace
}  // namespace ukemi
