// summary.json: exactly the DESIGN.md §3 keys, in order, parsed back with nlohmann.
#include "report/summary_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/common/report_fixtures.h"

namespace ukemi {
namespace {

std::vector<std::string> Keys(const nlohmann::json& object) {
  std::vector<std::string> keys;
  for (auto it = object.begin(); it != object.end(); ++it) keys.push_back(it.key());
  return keys;
}

std::vector<std::string> OrderedKeys(const nlohmann::ordered_json& object) {
  std::vector<std::string> keys;
  for (auto it = object.begin(); it != object.end(); ++it) keys.push_back(it.key());
  return keys;
}

const std::vector<std::string> kTopKeys = {"scenario", "file", "strategy", "passed", "complete",
                                           "sim_time_s", "wall_time_s", "expectations", "metrics",
                                           "controller_events"};
const std::vector<std::string> kExpectationKeys = {"text", "line", "passed",
                                                   "measured", "limit", "unit"};
const std::vector<std::string> kMetricKeys = {
    "imu_peak_mps2",     "imu_peak_z_mps2",     "joint_limit_hits", "joints_at_limit",
    "fall_detected_s",   "first_impact_s",      "first_impact_bodies", "first_impact_peak_force_n", "max_torque_ratio", "max_joint_excursion_rad", "max_excursion_joint",
    "final_com_speed_mps", "rest_time_s",       "min_singularity_angle_deg", "control_ticks",
    "qp_solve_ms_median", "qp_solve_ms_max",    "realtime_factor", "qp_solves", "qp_failures",
    "control_tick_ms_median", "control_tick_ms_max", "controller_time_s", "qp_backend", "fall_type", "landings"};

TEST(SummaryJsonTest, KeysExactlyAsDesignedAndInOrder) {
  const nlohmann::ordered_json j = SummaryJson(testing::MakeReport());
  EXPECT_EQ(OrderedKeys(j), kTopKeys);
  ASSERT_EQ(j["expectations"].size(), 2u);
  for (const auto& e : j["expectations"]) EXPECT_EQ(OrderedKeys(e), kExpectationKeys);
  EXPECT_EQ(OrderedKeys(j["metrics"]), kMetricKeys);
}

TEST(SummaryJsonTest, ValuesAndNulls) {
  const nlohmann::ordered_json j = SummaryJson(testing::MakeReport());
  EXPECT_EQ(j["scenario"], "drop <1 m> & \"friends\"");
  EXPECT_EQ(j["strategy"], "stiff");
  EXPECT_EQ(j["passed"], false);  // one expectation failed
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["expectations"][1]["line"], 6);
  EXPECT_DOUBLE_EQ(j["expectations"][1]["measured"].get<double>(), 312.5);
  EXPECT_EQ(j["expectations"][1]["unit"], "m/s^2");
  EXPECT_TRUE(j["metrics"]["first_impact_s"].is_null());
  EXPECT_TRUE(j["metrics"]["min_singularity_angle_deg"].is_null());
  EXPECT_TRUE(j["metrics"]["joints_at_limit"].is_array());
  EXPECT_EQ(j["metrics"]["control_ticks"], 200);
  EXPECT_DOUBLE_EQ(j["metrics"]["imu_peak_mps2"].get<double>(), 9.81);
}

TEST(SummaryJsonTest, IntervalLimitIsAPair) {
  ExpectationResult r;
  r.kind = ExpectationKind::kFirstImpactWithin;
  r.limit_low = 0.4;
  r.limit = 0.5;
  const nlohmann::ordered_json j = ExpectationJson(r);
  ASSERT_TRUE(j["limit"].is_array());
  EXPECT_DOUBLE_EQ(j["limit"][0].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(j["limit"][1].get<double>(), 0.5);
  EXPECT_TRUE(j["measured"].is_null());
}

TEST(SummaryJsonTest, WrittenFileParsesBackAndIsDeterministic) {
  const std::string dir = ::testing::TempDir() + "/summary_json_test";
  std::filesystem::remove_all(dir);
  const RunReport report = testing::MakeReport();
  WriteSummaryJson(dir + "/a/summary.json", report);
  WriteSummaryJson(dir + "/b/summary.json", report);
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string a = read(dir + "/a/summary.json");
  EXPECT_EQ(a, read(dir + "/b/summary.json"));
  const nlohmann::json parsed = nlohmann::json::parse(a);
  std::vector<std::string> sorted = kTopKeys;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(Keys(parsed), sorted);
}

}  // namespace
}  // namespace ukemi
