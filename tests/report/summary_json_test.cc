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

const std::vector<std::string> kTopKeys = {
    "scenario",   "file",        "strategy",     "passed",  "complete",
    "sim_time_s", "wall_time_s", "expectations", "metrics", "controller_events",
    "robot"};
const std::vector<std::string> kExpectationKeys = {"text", "line", "passed",
                                                   "measured", "limit", "unit"};
const std::vector<std::string> kMetricKeys = {"imu_peak_mps2",
                                              "imu_peak_z_mps2",
                                              "joint_limit_hits",
                                              "joints_at_limit",
                                              "fall_detected_s",
                                              "first_impact_s",
                                              "first_impact_bodies",
                                              "first_impact_peak_force_n",
                                              "last_impact_s",
                                              "com_rise_after_last_impact_m",
                                              "max_torque_ratio",
                                              "max_joint_excursion_rad",
                                              "max_excursion_joint",
                                              "k_chatter",
                                              "k_chatter_joint",
                                              "final_com_speed_mps",
                                              "rest_time_s",
                                              "min_singularity_angle_deg",
                                              "control_ticks",
                                              "qp_solve_ms_median",
                                              "qp_solve_ms_max",
                                              "realtime_factor",
                                              "qp_solves",
                                              "qp_failures",
                                              "qp_relaxed",
                                              "control_tick_ms_median",
                                              "control_tick_ms_max",
                                              "controller_time_s",
                                              "qp_backend",
                                              "fall_type",
                                              "landings"};

TEST(SummaryJsonTest, KeysExactlyAsDesignedAndInOrder) {
  const nlohmann::ordered_json j = SummaryJson(testing::MakeReport());
  EXPECT_EQ(OrderedKeys(j), kTopKeys);
  ASSERT_EQ(j["expectations"].size(), 2u);
  for (const auto& e : j["expectations"]) EXPECT_EQ(OrderedKeys(e), kExpectationKeys);
  EXPECT_EQ(OrderedKeys(j["metrics"]), kMetricKeys);
}

TEST(SummaryJsonTest, RobotSectionSaysWhereEachArmatureCameFrom) {
  RobotDescription robot;
  auto joint = [&](const std::string& name, double armature, const std::string& source) {
    BodyDescription b;
    b.name = name + "_link";
    b.parent = robot.bodies.empty() ? -1 : 0;
    b.joint.name = robot.bodies.empty() ? "root" : name;
    b.joint.type = robot.bodies.empty() ? JointType::kFree : JointType::kRevolute;
    b.joint.armature = armature;
    b.joint.armature_source = source;
    robot.bodies.push_back(b);
  };
  joint("base", 0, "");
  joint("hip", 0.1, "/r/talos.srdf <rotor_params>");
  joint("knee", 0.1, "/r/talos.srdf <rotor_params>");
  joint("wrist", 0.2, "/r/rotor_inertia.txt");
  joint("grip", 0, "");
  joint("elbow", 0, "");
  InertiaRepair fix;
  fix.link = "hand";
  fix.reason = "the tensor is zero";
  fix.after = Eigen::Vector3d(1e-5, 1e-5, 1e-5);
  fix.max_change = 1e-5;
  robot.inertia_repairs.push_back(fix);
  RobotSpec spec;
  spec.armature["elbow"] = 0.3;  // A `joint elbow armature` line.
  RunReport report = testing::MakeReport();
  report.robot = MakeRobotReport(robot, spec);
  const nlohmann::ordered_json j = SummaryJson(report)["robot"];
  EXPECT_EQ(OrderedKeys(j),
            (std::vector<std::string>{"armature", "joints_without_armature", "inertia_repairs"}));
  ASSERT_EQ(j["armature"].size(), 5u);
  EXPECT_EQ(j["armature"][0]["joint"], "hip");
  EXPECT_EQ(j["armature"][0]["source"], "/r/talos.srdf <rotor_params>");
  EXPECT_DOUBLE_EQ(j["armature"][2]["armature"].get<double>(), 0.2);
  EXPECT_TRUE(j["armature"][3]["source"].is_null());
  EXPECT_EQ(j["armature"][4]["source"], "scenario");
  EXPECT_DOUBLE_EQ(j["armature"][4]["armature"].get<double>(), 0.3);
  EXPECT_EQ(j["joints_without_armature"], nlohmann::ordered_json::array({"grip"}));
  ASSERT_EQ(j["inertia_repairs"].size(), 1u);
  EXPECT_EQ(j["inertia_repairs"][0]["link"], "hand");
  EXPECT_EQ(j["inertia_repairs"][0]["reason"], "the tensor is zero");
  EXPECT_EQ(report.robot.ArmatureLine(),
            "armature: 2 of 5 joints from talos.srdf <rotor_params>, 1 of 5 joints from "
            "rotor_inertia.txt, 1 of 5 joints from the scenario's joint lines; none for 1 of 5: "
            "grip");
  const RobotDescription none;
  report.robot = MakeRobotReport(none, spec);
  EXPECT_EQ(report.robot.ArmatureLine(), "armature:");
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

TEST(SummaryJsonTest, LastImpactAndComRiseNullWithoutAnImpact) {
  RunReport report = testing::MakeReport();
  nlohmann::ordered_json j = SummaryJson(report);
  EXPECT_TRUE(j["metrics"]["last_impact_s"].is_null());
  EXPECT_TRUE(j["metrics"]["com_rise_after_last_impact_m"].is_null());
  report.metrics.last_impact_s = 0.93;
  report.metrics.com_rise_after_last_impact_m = 0.012;
  j = SummaryJson(report);
  EXPECT_DOUBLE_EQ(j["metrics"]["last_impact_s"].get<double>(), 0.93);
  EXPECT_DOUBLE_EQ(j["metrics"]["com_rise_after_last_impact_m"].get<double>(), 0.012);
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
