// `ukemi check`'s warnings (docs/cli.md "Warnings", api/standing_checks.h): each one on a small
// robot or posture that triggers it, the numbers behind them on hrp4like, and hrp4like's
// reference scenes free of them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "api/standing_checks.h"
#include "engine/world/world.h"
#include "ukemi/ukemi.h"

namespace ukemi {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> Warnings(const RunResult& r) {
  std::vector<std::string> w;
  for (const Diagnostic& d : r.diagnostics)
    if (d.severity == Severity::kWarning) w.push_back(FormatDiagnostic(d));
  return w;
}

size_t Count(const std::vector<std::string>& warnings, const std::string& part) {
  size_t n = 0;
  for (const std::string& w : warnings) n += w.find(part) != std::string::npos ? 1 : 0;
  return n;
}

class StartWarnings : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / "ukemi_start_warnings" / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A 0.2 m x 0.1 m foot (the free base, four contact spheres of 1 cm at its corners) and a
  /// 10 kg mast on a pitch joint `mast` (its CoM 0.5 m above the joint, effort `mast_effort`);
  /// with `finger`, a 10 g link on a joint of 10 N*m at the mast's top.
  fs::path TinyRobot(double mast_effort, bool finger = false) const {
    std::ostringstream u;
    u << R"(<robot name="tiny">
  <link name="foot">
    <inertial><origin xyz="0 0 0.01"/><mass value="1"/><inertia ixx="0.001" iyy="0.004" izz="0.005" ixy="0" ixz="0" iyz="0"/></inertial>
)";
    for (double x : {-0.1, 0.1})
      for (double y : {-0.05, 0.05})
        u << "    <collision><origin xyz=\"" << x << " " << y
          << " 0.01\"/><geometry><sphere radius=\"0.01\"/></geometry></collision>\n";
    u << R"(  </link>
  <link name="mast">
    <inertial><origin xyz="0 0 0.5"/><mass value="10"/><inertia ixx="0.1" iyy="0.1" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="mast" type="revolute">
    <parent link="foot"/><child link="mast"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort=")"
      << mast_effort << R"(" velocity="5"/>
  </joint>
)";
    if (finger)
      u << R"(  <link name="finger">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.01"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="finger" type="revolute">
    <parent link="mast"/><child link="finger"/><origin xyz="0 0 1"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="5"/>
  </joint>
)";
    u << "</robot>\n";
    const fs::path urdf = dir_ / "tiny.urdf";
    std::ofstream(urdf) << u.str();
    return urdf;
  }

  RunResult CheckText(const std::string& text) const {
    const fs::path scene = dir_ / "t.fall";
    std::ofstream(scene) << text;
    return Check(LoadScene(scene.string()));
  }

  static std::string TinyScene(const std::string& mast_angle) {
    return "scenario \"tiny\"\nrobot \"tiny.urdf\"\njoint mast = " + mast_angle +
           "\nground friction 0.8\ncontroller none\nsimulate 1 s\n";
  }

  fs::path dir_;
};

TEST(SampledPd, TheBoundOfAZeroOrderHoldPd) {
  const double T = 0.005, I = 0.01;
  // Critically damped (B = 2 sqrt(K I)): stable iff K T^2 < I.
  auto critical = [&](double K) { return SampledPdStable(K, 2 * std::sqrt(K * I), I, T); };
  EXPECT_TRUE(critical(0.9 * I / (T * T)));
  EXPECT_FALSE(critical(1.1 * I / (T * T)));
  // Too much damping for the inertia (B T >= 2 I), too little for the stiffness (K T >= 2 B).
  EXPECT_FALSE(SampledPdStable(1, 2.01 * I / T, I, T));
  EXPECT_TRUE(SampledPdStable(1, 1.99 * I / T, I, T));
  EXPECT_FALSE(SampledPdStable(100, 0.49 * 100 * T, I, T));
  EXPECT_TRUE(SampledPdStable(100, 0.51 * 100 * T, I, T));
}

TEST_F(StartWarnings, ComOverTheFootGivesNone) {
  TinyRobot(100);
  const RunResult r = CheckText(TinyScene("0 deg"));
  ASSERT_EQ(r.code, ExitCode::kOk) << r.messages;
  EXPECT_TRUE(Warnings(r).empty()) << r.messages;
}

TEST_F(StartWarnings, ComNearTheEdgeAndOutside) {
  TinyRobot(100);
  // The toe edge is at x = 0.1 m (the spheres' lowest points). The mast's CoM 0.5 m up: 11 deg
  // puts the whole CoM (with the 1 kg foot) 10 * 0.5 * sin 11 deg / 11 = 8.7 cm forward, 1.3 cm
  // inside the edge; 15 deg 1.8 cm beyond it; 5 deg 4 cm forward, 5 cm from the side edges.
  RunResult r = CheckText(TinyScene("11 deg"));
  ASSERT_EQ(r.code, ExitCode::kOk) << r.messages;
  std::vector<std::string> w = Warnings(r);
  ASSERT_EQ(Count(w, "the CoM is 1.3 cm inside the edge of the support polygon"), 1u) << r.messages;
  EXPECT_EQ(Count(w, "t.fall:2:7:"), w.size()) << r.messages;  // At the robot line.
  r = CheckText(TinyScene("15 deg"));
  w = Warnings(r);
  EXPECT_EQ(Count(w, "the CoM is 1.8 cm outside the support polygon"), 1u) << r.messages;
  r = CheckText(TinyScene("5 deg"));
  EXPECT_EQ(Count(Warnings(r), "support polygon"), 0u) << r.messages;
}

TEST_F(StartWarnings, JointTooWeakForThePosture) {
  // At 5 deg the mast needs 10 kg * 9.81 * 0.5 m * sin 5 deg = 4.27 N*m.
  TinyRobot(4);
  RunResult r = CheckText(TinyScene("5 deg"));
  ASSERT_EQ(r.code, ExitCode::kOk) << r.messages;
  EXPECT_EQ(Count(Warnings(r), "joint 'mast' needs 4.27 N*m to hold the start posture"), 1u)
      << r.messages;
  TinyRobot(5);
  r = CheckText(TinyScene("5 deg"));
  EXPECT_EQ(Count(Warnings(r), "to hold the start posture"), 0u) << r.messages;
}

TEST_F(StartWarnings, UnstableSampledGainsAndALightLinkWithoutArmature) {
  // The finger: K = 20 * 10 = 200 N*m/rad on about 2e-6 kg*m^2: K T^2 = 0.005 >> I.
  TinyRobot(100, true);
  RunResult r = CheckText(TinyScene("0 deg"));
  ASSERT_EQ(r.code, ExitCode::kOk) << r.messages;
  std::vector<std::string> w = Warnings(r);
  EXPECT_EQ(Count(w, "joint 'finger': its servo gains K = 200"), 1u) << r.messages;
  EXPECT_EQ(Count(w, "joint 'mast': its servo gains"), 0u) << r.messages;
  EXPECT_EQ(Count(w, "1 light link has no armature"), 1u) << r.messages;
  EXPECT_EQ(Count(w, "finger (0.01 kg)"), 1u) << r.messages;
  EXPECT_EQ(Count(w, "t.fall:2:7:"), 2u) << r.messages;  // At the robot line.
  // Armature makes both go: I = 0.06 > K T^2 = 0.005.
  r = CheckText(TinyScene("0 deg") + "joint finger armature 0.06 kg*m^2\n");
  EXPECT_TRUE(Warnings(r).empty()) << r.messages;
}

TEST_F(StartWarnings, WeakMotorsOnHrp4likeWarnAtThePostureLine) {
  // hrp4like's motors at 1 % of their effort cannot hold the half-sitting posture.
  const RunResult r =
      CheckText("scenario \"h\"\nrobot \"" UKEMI_SOURCE_DIR
                "/robots/hrp4like/hrp4like.urdf\" posture half_sitting\nrobot effort scale 0.01\n"
                "ground friction 0.8\ncontroller none\nsimulate 1 s\n");
  ASSERT_EQ(r.code, ExitCode::kOk) << r.messages;
  const std::vector<std::string> w = Warnings(r);
  EXPECT_GE(Count(w, "to hold the start posture against gravity"), 1u) << r.messages;
  EXPECT_EQ(Count(w, "joint 'R_KNEE_P' needs"), 1u) << r.messages;
  // At the posture name of the robot line.
  EXPECT_EQ(Count(w, "t.fall:2:"), w.size()) << r.messages;
  EXPECT_EQ(Count(w, "posture half_sitting\n"), w.size()) << r.messages;
}

TEST_F(StartWarnings, StrictMakesWarningsErrors) {
  TinyRobot(100);
  const fs::path scene = dir_ / "t.fall";
  std::ofstream(scene) << TinyScene("15 deg");
  SceneCheck c = CheckScene(scene.string(), {}, {}, false);
  EXPECT_EQ(c.result.code, ExitCode::kOk) << c.result.messages;
  c = CheckScene(scene.string(), {}, {}, true);
  EXPECT_EQ(c.result.code, ExitCode::kInvalidInput);
  EXPECT_NE(c.result.messages.find("error: 1 warning, and --strict makes warnings errors"),
            std::string::npos)
      << c.result.messages;
  std::ofstream(scene) << TinyScene("0 deg");
  EXPECT_EQ(CheckScene(scene.string(), {}, {}, true).result.code, ExitCode::kOk);
}

/// hrp4like copied into the test's folder with its fall_controller.txt edited by `edit`.
fs::path Hrp4likeWith(const fs::path& dir, const std::function<std::string(std::string)>& edit) {
  const fs::path from = fs::path(UKEMI_SOURCE_DIR) / "robots" / "hrp4like";
  const fs::path to = dir / "hrp4like";
  fs::copy(from, to, fs::copy_options::recursive);
  std::ifstream in(to / "fall_controller.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  in.close();
  std::ofstream(to / "fall_controller.txt") << edit(ss.str());
  return to / "hrp4like.urdf";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST_F(StartWarnings, ShortChainsAndLimbsWithoutCollisionGeometry) {
  Hrp4likeWith(dir_, [](std::string s) {
    s = Replace(s, "chain L_hand L_forearm L_upper_arm comply", "chain L_hand L_forearm comply");
    s = Replace(s, "limb left_knee L_shank 0.085 0 0 chain L_shank L_thigh",
                "limb left_knee L_shank 0.085 0 0 chain L_shank");
    // R_wrist_y_link carries no collision sphere.
    s = Replace(s, "limb right_hand R_hand 0 0 -0.05", "limb right_hand R_wrist_y_link 0 0 -0.05");
    return s;
  });
  const RunResult r = CheckText(
      "scenario \"h\"\nrobot \"hrp4like/hrp4like.urdf\" posture half_sitting\nground\n"
      "controller stiff\nsimulate 1 s\n");
  ASSERT_EQ(r.code, ExitCode::kOk) << r.messages;
  const std::vector<std::string> w = Warnings(r);
  EXPECT_EQ(w.size(), 3u) << r.messages;
  EXPECT_EQ(Count(w,
                  "fall_controller.txt:11:6: warning: limb 'left_hand' has 2 frames in its "
                  "chain, fewer than 3"),
            1u)
      << r.messages;
  EXPECT_EQ(Count(w,
                  "fall_controller.txt:13:6: warning: limb 'left_knee' has 1 frame in its "
                  "chain, fewer than 2"),
            1u)
      << r.messages;
  EXPECT_EQ(
      Count(w,
            "limb 'right_hand' lands on 'R_wrist_y_link' (body 'R_wrist_y_link'), which has no "
            "collision geometry"),
      1u)
      << r.messages;
}

TEST(StartWarningsOnRobots, Hrp4likeReferenceScenesHaveNone) {
  for (const char* scene :
       {"back_fall", "back_fall_mattress", "cluttered_boxes", "drop_1m", "front_fall",
        "front_fall_mattress", "side_fall", "small_push", "table", "wall_push", "pendulum_2dof"}) {
    const RunResult r =
        Check(LoadScene(std::string(UKEMI_SOURCE_DIR) + "/scenes/" + scene + ".fall"));
    ASSERT_EQ(r.code, ExitCode::kOk) << scene << r.messages;
    EXPECT_TRUE(Warnings(r).empty()) << scene << "\n" << r.messages;
  }
}

TEST(StartWarningsOnRobots, Hrp4likeStandsWithMarginAndStrengthToSpare) {
  // The numbers behind the warnings on hrp4like's half-sitting posture: the CoM well inside
  // the feet, every joint below its limit, the ankles' torque that of the weight's lever arm.
  const RunResult r = Check(LoadScene(UKEMI_SOURCE_DIR "/scenes/small_push.fall"));
  ASSERT_EQ(r.code, ExitCode::kOk) << r.messages;
  const World world(*r.robot, r.scenario->world);
  const std::optional<StandingSupport> s = SupportAtStart(world, r.scenario->world);
  ASSERT_TRUE(s.has_value());
  EXPECT_GT(s->margin, kComEdgeMargin);
  EXPECT_LT(s->margin, 0.15);  // Inside feet a few decimetres long.
  EXPECT_GE(s->polygon.size(), 4u);
  const std::optional<std::vector<double>> tau = HoldingTorques(world, r.scenario->world);
  ASSERT_TRUE(tau.has_value());
  const std::vector<std::string>& names = world.model().joint_names();
  double ankles = 0;
  for (size_t j = 0; j < names.size(); ++j) {
    EXPECT_LE(std::abs((*tau)[j]), world.model().joint_effort()(static_cast<long>(j))) << names[j];
    if (names[j] == "R_ANKLE_P" || names[j] == "L_ANKLE_P") ankles += (*tau)[j];
  }
  // Both ankles together carry the weight above them: |sum| <= m g * (CoM to ankle, < 10 cm).
  EXPECT_LT(std::abs(ankles), r.robot->TotalMass() * 9.81 * 0.1);
}

}  // namespace
}  // namespace ukemi
