// The command-line arguments checked before anything runs (ukemi/prechecks.h, and the map
// metric of ukemi/sweep_merge.h): `run --snapshot` times, `compare --strategies`, and
// `sweep`/`merge --metric`.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "report/summary_json.h"
#include "sweep/sweep_results.h"
#include "ukemi/ukemi.h"

namespace ukemi {
namespace {

/// A scene file name in the source tree's scenes/, so that the include resolves.
const std::string kName = UKEMI_SOURCE_DIR "/scenes/prechecks_test.fall";
const std::string kStanding =
    "include \"common/hrp4like_standing.fall\"\nsimulate 0.3 s\nexpect no joint limit hit\n";

TEST(CheckSnapshotTimes, ATimeAfterTheEndMakesTheSceneInvalid) {
  LoadedScene scene = LoadSceneText(kStanding, kName);
  ASSERT_TRUE(scene.ok()) << scene.FormatDiagnostics();
  CheckSnapshotTimes(scene, {0.1, 5.0}, {"0.1", "5s"});
  EXPECT_FALSE(scene.ok());
  EXPECT_EQ(scene.FormatDiagnostics(),
            "--snapshot:2:1: error: --snapshot 5 s comes after the simulation of " + kName +
                " ends (0.3 s)\n"
                "  5s\n"
                "  ^~\n"
                "  hint: ask for a time up to 0.3 s, or lengthen the simulation (--set "
                "duration=5s)\n");
  // Simulate refuses it at once, without simulating.
  const RunResult r = Simulate(scene);
  EXPECT_EQ(r.code, ExitCode::kInvalidInput);
  EXPECT_FALSE(r.simulated);
}

TEST(CheckSnapshotTimes, TimesUpToTheEndPass) {
  LoadedScene scene = LoadSceneText(kStanding, kName);
  CheckSnapshotTimes(scene, {0.0, 0.3}, {"0", "300ms"});
  EXPECT_TRUE(scene.ok()) << scene.FormatDiagnostics();
  EXPECT_TRUE(scene.diagnostics.empty());
}

TEST(CheckSnapshotTimes, WithoutTheWrittenTextAndOnAnInvalidScene) {
  LoadedScene scene = LoadSceneText(kStanding, kName);
  CheckSnapshotTimes(scene, {0.5});
  ASSERT_EQ(scene.diagnostics.size(), 1u);
  EXPECT_EQ(scene.diagnostics[0].source_line, "0.5 s");
  // An invalid scene is left as it is: its own errors say what is wrong.
  LoadedScene broken = LoadSceneText("simulate 3 m\n", kName);
  ASSERT_FALSE(broken.ok());
  const size_t before = broken.diagnostics.size();
  CheckSnapshotTimes(broken, {5.0}, {"5"});
  EXPECT_EQ(broken.diagnostics.size(), before);
}

TEST(ParseStrategyList, SplitsAtCommas) {
  std::string error = "stale";
  EXPECT_EQ(ParseStrategyList({"stiff,none"}, error), (std::vector<std::string>{"stiff", "none"}));
  EXPECT_EQ(error, "");
  EXPECT_EQ(ParseStrategyList({"stiff", "zero,none"}, error),
            (std::vector<std::string>{"stiff", "zero", "none"}));
}

TEST(ParseStrategyList, EmptyListsAndItemsAreErrors) {
  std::string error;
  EXPECT_TRUE(ParseStrategyList({}, error).empty());
  EXPECT_EQ(error, "--strategies needs at least one strategy, got none");
  EXPECT_TRUE(ParseStrategyList({""}, error).empty());
  EXPECT_EQ(error, "--strategies needs at least one strategy, got an empty list");
  EXPECT_TRUE(ParseStrategyList({"stiff,,none"}, error).empty());
  EXPECT_EQ(error, "--strategies 'stiff,,none': strategy 2 of 3 is empty");
  EXPECT_TRUE(ParseStrategyList({"stiff,"}, error).empty());
  EXPECT_EQ(error, "--strategies 'stiff,': strategy 2 of 2 is empty");
  EXPECT_TRUE(ParseStrategyList({","}, error).empty());
  EXPECT_EQ(error, "--strategies ',': strategy 1 of 2 is empty");
}

TEST(ParseStrategyList, AStrategyListedTwiceIsAnError) {
  std::string error;
  EXPECT_TRUE(ParseStrategyList({"stiff,none,stiff"}, error).empty());
  EXPECT_EQ(error,
            "--strategies 'stiff,none,stiff' lists 'stiff' twice: its runs would share one output "
            "folder");
}

/// Every metric summary.json has, each optional one set, so that the numbers show as numbers.
nlohmann::ordered_json FilledMetricsJson() {
  Metrics m;
  for (std::optional<double>* x :
       {&m.imu_peak_mps2, &m.imu_peak_z_mps2, &m.fall_detected_s, &m.first_impact_s,
        &m.first_impact_peak_force_n, &m.last_impact_s, &m.com_rise_after_last_impact_m,
        &m.max_torque_ratio, &m.max_joint_excursion_rad, &m.final_com_speed_mps, &m.rest_time_s,
        &m.min_singularity_angle_deg, &m.qp_solve_ms_median, &m.qp_solve_ms_max,
        &m.control_tick_ms_median, &m.control_tick_ms_max, &m.controller_time_s,
        &m.realtime_factor})
    *x = 1.0;
  m.joints_at_limit = {"R_KNEE_P"};
  m.first_impact_bodies = {"R_hand"};
  m.max_excursion_joint = "R_KNEE_P";
  m.k_chatter = 1.0;
  m.k_chatter_joint = "R_KNEE_P";
  m.qp_backend = "goldfarb_idnani";
  m.fall_type = "front";
  m.landings.push_back(Metrics::Landing{});
  return MetricsJson(m);
}

TEST(MapMetrics, AreSummaryJsonsNumericMetricsWithoutTheTimings) {
  const nlohmann::ordered_json all = FilledMetricsJson();
  std::vector<std::string> numeric;
  for (const auto& [key, value] : all.items()) {
    // Every metric is classified: a new one must be added to MapMetrics or the refusals.
    if (value.is_number() && !IsTimingMetric(key)) {
      numeric.push_back(key);
      EXPECT_EQ(CheckMapMetric(key), "") << key;
    } else if (IsTimingMetric(key)) {
      EXPECT_NE(CheckMapMetric(key).find("is a wall-clock timing"), std::string::npos) << key;
    } else {
      EXPECT_EQ(CheckMapMetric(key).rfind("metric '" + key +
                                              "' is not a number: a map needs a "
                                              "numeric metric (numeric metrics: imu_peak_mps2, ",
                                          0),
                0u)
          << key << ": " << CheckMapMetric(key);
    }
  }
  EXPECT_EQ(numeric, MapMetrics());
}

TEST(MapMetrics, UnknownOnesAreRefusedBeforeAnythingIsRead) {
  EXPECT_EQ(
      CheckMapMetric("nosuch_metric")
          .rfind("unknown metric 'nosuch_metric' for --metric (numeric metrics: imu_peak_mps2, "
                 "imu_peak_z_mps2, joint_limit_hits, ",
                 0),
      0u);
  // MergeSweep checks the metric first: the folder is not even read.
  const MergeResult merged = MergeSweep({"/nonexistent/sweep"}, "/nonexistent/sweep", "landings");
  EXPECT_EQ(merged.code, ExitCode::kInvalidInput);
  EXPECT_EQ(merged.error, CheckMapMetric("landings"));
  EXPECT_TRUE(merged.files.empty());
}

}  // namespace
}  // namespace ukemi
