// Faults (issue "Outputs that never lie"): what is knowable before simulating is checked before
// simulating. `ukemi check` refuses it, and run, compare, sweep and merge exit 2 with the
// diagnostic before any simulation starts, leaving no output folder behind: contacts measured
// on a body without collision geometry, an expectation interval past the end, a --snapshot
// past the end, a map metric that does not exist or is not a number, an empty strategy list,
// and a joint that starts outside its limits.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/faults/fault_fixture.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;
using test::ProcessResult;
using test::ReadWholeFile;

constexpr const char* kStanding =
    "include \"" UKEMI_TEST_SOURCE_DIR "/scenes/common/hrp4like_standing.fall\"\n";

using test::Has;

class PrecheckTest : public test::FaultFolderTest {
 protected:
  /// A hrp4like standing scene of 0.3 s with `body` after the include.
  std::string Scene(const std::string& body) const {
    return Write("s.fall",
                 std::string(kStanding) + "scenario \"precheck\"\nsimulate 0.3 s\n" + body);
  }
  /// The output folder the commands are pointed at; it must never appear.
  std::string Out() const { return (dir_ / "out").string(); }
  /// `check SCENE ARGS` and `run SCENE --out OUT ARGS` both refuse the scene with `message`
  /// (and the same diagnostic), and the run writes nothing (not even results/).
  void RefusedBeforeSimulating(const std::string& scene, const std::string& message,
                               const std::vector<std::string>& args = {}) const {
    std::vector<std::string> check = {"check", scene};
    check.insert(check.end(), args.begin(), args.end());
    const ProcessResult c = Ukemi(check);
    EXPECT_EQ(c.code, 2) << c.err;
    EXPECT_TRUE(Has(c.err, message));
    EXPECT_FALSE(Has(c.out, "ok:"));
    std::vector<std::string> run = {"run", scene, "--out", Out()};
    run.insert(run.end(), args.begin(), args.end());
    const ProcessResult r = Ukemi(run);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(Has(r.err, message));
    EXPECT_FALSE(fs::exists(Out()));
    EXPECT_FALSE(fs::exists(dir_ / "results"));
  }
};

// 1. Contacts measured on a body without collision geometry: `check` said ok, and the run
// failed the expectation with "-".
TEST_F(PrecheckTest, MaxContactForceOnABodyWithoutCollisionGeometry) {
  const std::string scene = Scene("expect max contact force on neck_y_link < 400 N\n");
  RefusedBeforeSimulating(
      scene, scene +
                 ":4:29: error: body 'neck_y_link' of robot 'hrp4like' has no collision "
                 "geometry: it never touches anything, so it has no contacts to measure\n"
                 "  expect max contact force on neck_y_link < 400 N\n"
                 "                              ^~~~~~~~~~~\n"
                 "  hint: bodies with collision geometry: waist, torso, L_upper_arm, "
                 "L_forearm, L_hand, head, R_upper_arm, R_forearm, R_hand, L_thigh, L_shank, "
                 "L_foot, R_thigh, R_shank, R_foot\n");
}

TEST_F(PrecheckTest, FirstContactOnABodyWithoutCollisionGeometry) {
  const std::string scene = Scene("expect first contact on {R_hand, neck_y_link}\n");
  RefusedBeforeSimulating(scene, scene +
                                     ":4:34: error: body 'neck_y_link' of robot 'hrp4like' "
                                     "has no collision geometry");
}

// 2. An expectation interval past the end: only its lower bound was checked.
TEST_F(PrecheckTest, FirstImpactIntervalPastTheEnd) {
  const std::string scene = Scene("expect first impact within [0.1 s, 5 s]\n");
  RefusedBeforeSimulating(scene, scene +
                                     ":4:36: error: the interval ends at 5 s, after the simulation "
                                     "ends (0.3 s)\n"
                                     "  expect first impact within [0.1 s, 5 s]\n"
                                     "                                     ^~~\n"
                                     "  hint: end it by 0.3 s, or lengthen 'simulate'\n");
}

TEST_F(PrecheckTest, IntervalPastTheEndOfASetDuration) {
  const std::string scene =
      Write("t.fall", std::string(kStanding) + "expect first impact within [0.1 s, 2 s]\n");
  RefusedBeforeSimulating(scene,
                          scene +
                              ":2:36: error: the interval ends at 2 s, after the simulation "
                              "ends (0.3 s)",
                          {"--set", "duration=0.3s"});
}

// A record period longer than the run recorded only t = 0: "simulated 0 s", an IMU peak of
// 1e-16 m/s^2, and the expectations passed on that one sample.
TEST_F(PrecheckTest, RecordPeriodLongerThanTheRun) {
  const std::string scene = Scene("simulate record every 1 s\nexpect imu peak < 8 g\n");
  RefusedBeforeSimulating(scene, scene +
                                     ":4:23: error: recording every 1 s is longer than the "
                                     "simulation (0.3 s): only t = 0 would be recorded");
}

// 3. `--snapshot 5s` on a 0.3 s scene wrote snapshot_5s.png (a picture of the last state).
TEST_F(PrecheckTest, SnapshotPastTheEnd) {
  const std::string scene = Scene("expect no joint limit hit\n");
  const ProcessResult r =
      Ukemi({"run", scene, "--out", Out(), "--snapshot", "0.1s", "--snapshot", "5s"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(Has(r.err, "--snapshot:2:1: error: --snapshot 5 s comes after the simulation of " +
                             scene +
                             " ends (0.3 s)\n"
                             "  5s\n"
                             "  ^~\n"
                             "  hint: ask for a time up to 0.3 s, or lengthen the simulation "
                             "(--set duration=5s)\n"));
  EXPECT_FALSE(fs::exists(Out()));
  EXPECT_FALSE(Has(r.out, "PASSED"));
}

// 4. A sweep's map metric: checked only after every run, leaving runs/ and a shard behind.
TEST_F(PrecheckTest, SweepWithAnUnknownMetric) {
  const std::string scene = Scene(
      "vary push.1.magnitude in {10 N, 20 N}\n"
      "push torso force (10, 0, 0) N at 0.05 s for 0.05 s\n");
  const ProcessResult r = Ukemi({"sweep", scene, "--out", Out(), "--metric", "nosuch_metric"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(Has(r.err,
                  "ukemi: error: unknown metric 'nosuch_metric' for --metric (numeric "
                  "metrics: imu_peak_mps2, imu_peak_z_mps2, joint_limit_hits, "
                  "fall_detected_s, first_impact_s, first_impact_peak_force_n, "
                  "last_impact_s, com_rise_after_last_impact_m, "
                  "max_torque_ratio, max_joint_excursion_rad, k_chatter, final_com_speed_mps, "
                  "rest_time_s, min_singularity_angle_deg, control_ticks, qp_solves, "
                  "qp_failures, qp_relaxed)\n"));
  EXPECT_FALSE(fs::exists(Out()));
  // Sharded too: the shard would not merge, but the flag is still wrong.
  EXPECT_EQ(Ukemi({"sweep", scene, "--out", Out(), "--shard", "0/2", "--metric", "landings"}).code,
            2);
  EXPECT_FALSE(fs::exists(Out()));
}

// A sweep of a scene that `check` refuses ran every run into runs/<i>/ (all invalid), then
// merged them; now it is refused before the first one, as is one whose last run is invalid.
TEST_F(PrecheckTest, SweepOfASceneCheckRefuses) {
  const std::string scene = Scene(
      "vary push.1.magnitude in {10 N, 20 N}\n"
      "push torso force (10, 0, 0) N at 0.05 s for 0.05 s\n"
      "expect max contact force on neck_y_link < 400 N\n");
  const ProcessResult r = Ukemi({"sweep", scene, "--out", Out()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(Has(r.err, scene + ":6:29: error: body 'neck_y_link' of robot 'hrp4like' has no "
                                 "collision geometry"));
  EXPECT_FALSE(Has(r.err, "run 0"));
  EXPECT_FALSE(fs::exists(Out()));
  const std::string late = Scene(
      "vary push.1.start in {0.05 s, 0.28 s}\n"
      "push torso force (10, 0, 0) N at 0.05 s for 0.05 s\n");
  const ProcessResult l = Ukemi({"sweep", late, "--out", Out()});
  EXPECT_EQ(l.code, 2) << l.err;
  EXPECT_TRUE(Has(l.err, late + ": error: run 1 of the sweep (push.1.start=0.28 s) is invalid:"));
  EXPECT_FALSE(fs::exists(Out()));
}

// merge of a non-numeric metric drew all-grey maps.
TEST_F(PrecheckTest, MergeOfANonNumericMetric) {
  const std::string scene = Scene(
      "vary push.1.magnitude in {10 N, 20 N}\n"
      "push torso force (10, 0, 0) N at 0.05 s for 0.05 s\n");
  const std::string sweep = (dir_ / "sweep").string();
  ASSERT_EQ(Ukemi({"sweep", scene, "--out", sweep, "--quiet"}).code, 0);
  for (const char* metric : {"landings", "fall_type", "qp_backend", "joints_at_limit",
                             "first_impact_bodies", "max_excursion_joint"}) {
    const std::string merged = (dir_ / ("merged_" + std::string(metric))).string();
    const ProcessResult r = Ukemi({"merge", sweep, "--out", merged, "--metric", metric});
    EXPECT_EQ(r.code, 2) << metric;
    EXPECT_TRUE(Has(r.err, "ukemi: error: metric '" + std::string(metric) +
                               "' is not a number: a map needs a numeric metric (numeric "
                               "metrics: imu_peak_mps2, "));
    EXPECT_FALSE(fs::exists(merged)) << metric;
  }
  // A numeric one still merges.
  const std::string merged = (dir_ / "merged").string();
  EXPECT_EQ(Ukemi({"merge", sweep, "--out", merged, "--metric", "max_torque_ratio"}).code, 0);
  EXPECT_TRUE(fs::exists(fs::path(merged) / "map_max_torque_ratio.png"));
}

// 5. An empty strategy list wrote a compare.json with strategy "".
TEST_F(PrecheckTest, CompareWithAnEmptyStrategyList) {
  const std::string scene = Scene("expect no joint limit hit\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "--strategies needs at least one strategy, got an empty list"},
      {"stiff,,none", "--strategies 'stiff,,none': strategy 2 of 3 is empty"},
      {",", "--strategies ',': strategy 1 of 2 is empty"},
      {"stiff,stiff", "--strategies 'stiff,stiff' lists 'stiff' twice"}};
  for (const auto& [list, message] : cases) {
    const ProcessResult r = Ukemi({"compare", scene, "--strategies", list, "--out", Out()});
    EXPECT_EQ(r.code, 2) << list;
    EXPECT_TRUE(Has(r.err, "ukemi: error: " + message));
    EXPECT_FALSE(fs::exists(Out())) << list;
  }
}

// 6. A joint that starts outside its limits: `check` said ok and the run crawled for minutes.
TEST_F(PrecheckTest, SetJointFarOutsideItsLimits) {
  const std::string scene = Scene("expect no joint limit hit\n");
  RefusedBeforeSimulating(scene,
                          "--set:1:16: error: joint 'R_KNEE_P' starts at 1e+09 deg, outside its "
                          "limits [0.7 deg, 124.7 deg]\n"
                          "  joint.R_KNEE_P=1e9 deg\n"
                          "                 ^~~~~~~\n",
                          {"--set", "joint.R_KNEE_P=1e9 deg"});
}

TEST_F(PrecheckTest, JointLineOutsideItsLimits) {
  const std::string scene = Scene("joint L_KNEE_P = -10 deg\n");
  RefusedBeforeSimulating(scene, scene +
                                     ":4:18: error: joint 'L_KNEE_P' starts at -10 deg, "
                                     "outside its limits [0.7 deg, 124.7 deg]");
}

TEST_F(PrecheckTest, PostureFileOutsideTheLimits) {
  Write("bot/hrp4like.urdf", ReadWholeFile(UKEMI_TEST_SOURCE_DIR "/robots/hrp4like/hrp4like.urdf"));
  const std::string posture = Write("bot/bent.txt", "R_HIP_P -0.38\nR_KNEE_P 3.0\n");
  const std::string scene = Write("p.fall",
                                  "robot \"bot/hrp4like.urdf\" posture bent\n"
                                  "simulate 0.3 s\n");
  RefusedBeforeSimulating(scene, posture +
                                     ":2:1: error: joint 'R_KNEE_P' starts at 171.887 deg, "
                                     "outside its limits [0.7 deg, 124.7 deg]");
  EXPECT_TRUE(
      Has(Ukemi({"check", scene}).err, scene + ":1:35: note: posture 'bent' is chosen here"));
}

}  // namespace
}  // namespace ukemi
