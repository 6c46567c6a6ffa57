// Names a scenario uses on its robot: checked against a robot built by hand (CheckRobotNames),
// then through ResolveScenario with the real robots (LoadUrdf, LoadPosture).
#include "dsl/robot_names.h"

#include <gtest/gtest.h>

#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

RobotDescription HandRobot() {
  RobotDescription r;
  r.name = "hand";
  auto body = [&](const std::string& name, int parent, const std::string& joint, JointType type) {
    BodyDescription b;
    b.name = name;
    b.parent = parent;
    b.joint.name = joint;
    b.joint.type = type;
    r.bodies.push_back(b);
    r.frames.push_back(NamedFrame{name, static_cast<int>(r.bodies.size()) - 1, Pose{}});
  };
  body("waist", -1, "root", JointType::kFree);
  body("torso", 0, "CHEST_P", JointType::kRevolute);
  body("R_shank", 0, "R_KNEE_P", JointType::kRevolute);
  body("slide", 0, "slider", JointType::kPrismatic);
  body("head", 1, "head_fixed", JointType::kWeld);
  r.bodies[2].merged_links = {"R_foot"};
  r.frames.push_back(NamedFrame{"R_sole", 2, Pose{}});
  r.frames.push_back(NamedFrame{"imu", 0, Pose{}});
  return r;
}

/// Parses kRobotLine + `body` (which must parse) and checks its names against HandRobot().
std::string NameErrors(const std::string& body) {
  const dsl_test::Parsed p = dsl_test::Parse(dsl_test::kRobotLine + body);
  EXPECT_TRUE(p.scenario) << p.text();
  if (!p.scenario) return p.text();
  DiagnosticList diags;
  const bool ok = CheckRobotNames(*p.scenario, HandRobot(), diags);
  EXPECT_EQ(ok, !diags.has_errors());
  return diags.Format();
}

TEST(RobotNames, KnownNamesPass) {
  EXPECT_EQ(NameErrors("push torso force (1, 0, 0) N at 1 s for 0.1 s\n"
                       "push R_sole force (1, 0, 0) N at 1 s for 0.1 s\n"
                       "impulse R_foot velocity (0, 0, -1) m/s at 1 s\n"
                       "expect first contact on {R_foot, R_shank}\n"
                       "expect max contact force on torso < 100 N\n"
                       "joint R_KNEE_P = 30 deg velocity 1 rad/s gains K 1 B 1\n"
                       "joint slider = 1 cm\nrobot imu imu\n"),
            "");
}

TEST(RobotNames, UnknownPushedBody) {
  EXPECT_EQ(NameErrors("push torsoo force (1, 0, 0) N at 1 s for 0.1 s\n"),
            "t.fall:2:6: error: robot 'hand' has no body or frame 'torsoo'\n"
            "  push torsoo force (1, 0, 0) N at 1 s for 0.1 s\n"
            "       ^~~~~~\n"
            "  hint: did you mean 'torso'? bodies and frames: waist, torso, R_shank, R_foot, "
            "slide, head, R_sole, imu\n");
}

TEST(RobotNames, UnknownContactBodyIsNotAFrame) {
  EXPECT_EQ(NameErrors("expect first contact on {R_sole, L_foot}\n"),
            "t.fall:2:26: error: robot 'hand' has no body 'R_sole'\n"
            "  expect first contact on {R_sole, L_foot}\n"
            "                           ^~~~~~\n"
            "  hint: bodies: waist, torso, R_shank, R_foot, slide, head\n"
            "t.fall:2:34: error: robot 'hand' has no body 'L_foot'\n"
            "  expect first contact on {R_sole, L_foot}\n"
            "                                   ^~~~~~\n"
            "  hint: did you mean 'R_foot'? bodies: waist, torso, R_shank, R_foot, slide, head\n");
}

TEST(RobotNames, UnknownJoint) {
  EXPECT_EQ(NameErrors("joint R_KNE_P = 30 deg\n"),
            "t.fall:2:7: error: robot 'hand' has no joint 'R_KNE_P'\n"
            "  joint R_KNE_P = 30 deg\n"
            "        ^~~~~~~\n"
            "  hint: did you mean 'R_KNEE_P'? joints: CHEST_P, R_KNEE_P, slider\n");
}

TEST(RobotNames, FixedJoint) {
  EXPECT_EQ(NameErrors("joint head_fixed gains K 1 B 1\n"),
            "t.fall:2:7: error: joint 'head_fixed' of robot 'hand' is fixed: it has no position, "
            "velocity or gains\n  joint head_fixed gains K 1 B 1\n        ^~~~~~~~~~\n");
}

TEST(RobotNames, UnitOfTheWrongJointType) {
  EXPECT_EQ(NameErrors("joint R_KNEE_P = 3 cm\njoint slider velocity 1 rad/s\n"),
            "t.fall:2:7: error: joint 'R_KNEE_P' is revolute: give it an angle (deg, rad) or an "
            "angular velocity (rad/s, deg/s)\n  joint R_KNEE_P = 3 cm\n        ^~~~~~~~\n"
            "t.fall:3:7: error: joint 'slider' is prismatic: give it a length (mm, cm, m) or a "
            "velocity (m/s)\n  joint slider velocity 1 rad/s\n        ^~~~~~\n");
}

TEST(RobotNames, UnknownImuFrame) {
  EXPECT_EQ(NameErrors("robot imu imu2\n"),
            "t.fall:2:11: error: robot 'hand' has no frame 'imu2'\n  robot imu imu2\n"
            "            ^~~~\n  hint: did you mean 'imu'? frames: waist, torso, R_shank, slide, "
            "head, R_sole, imu\n");
}

Scenario MustParseFile(const std::string& text) {
  const dsl_test::Parsed p = dsl_test::Parse(text);
  EXPECT_TRUE(p.scenario) << p.text();
  return p.scenario ? *p.scenario : Scenario{};
}

TEST(Resolve, LoadsTheRobotAndItsPostureWithOverrides) {
  Scenario s = MustParseFile(
      "robot \"hrp4like/hrp4like.urdf\" posture half_sitting\njoint R_KNEE_P = 1 rad\n"
      "push torso force (1, 0, 0) N at 1 s for 0.1 s\nexpect first contact on {R_foot, L_foot}\n");
  DiagnosticList diags;
  const auto robot = ResolveScenario(s, diags);
  ASSERT_TRUE(robot) << diags.Format();
  EXPECT_EQ(s.world.robot.posture.at("R_KNEE_P"), 1.0);
  EXPECT_NEAR(s.world.robot.posture.at("L_KNEE_P"), 0.720821, 1e-9);
  EXPECT_GE(robot->FindJoint("CHEST_P"), 0);
}

TEST(Resolve, PostureInTheUrdfsParentFolder) {
  Scenario s = MustParseFile("robot \"jvrc1/urdf/jvrc1.urdf\" posture half_sitting\n");
  DiagnosticList diags;
  ASSERT_TRUE(ResolveScenario(s, diags)) << diags.Format();
  EXPECT_NEAR(s.world.robot.posture.at("R_KNEE"), 0.72, 1e-9);
}

TEST(Resolve, UnknownPosture) {
  Scenario s = MustParseFile("robot \"hrp4like/hrp4like.urdf\" posture half_siting\n");
  DiagnosticList diags;
  EXPECT_FALSE(ResolveScenario(s, diags));
  EXPECT_EQ(diags.Format(),
            "t.fall:1:40: error: cannot find posture 'half_siting': no half_siting.txt beside the "
            "robot's URDF or in its parent folder\n"
            "  robot \"hrp4like/hrp4like.urdf\" posture half_siting\n"
            "                                         ^~~~~~~~~~~\n"
            "  hint: did you mean 'half_sitting'? postures found: half_sitting\n");
}

TEST(Resolve, UnknownBodyOnTheRealRobot) {
  Scenario s = MustParseFile(
      "robot \"hrp4like/hrp4like.urdf\"\npush torsoo force (1, 0, 0) N at 1 s for 0.1 s\n");
  DiagnosticList diags;
  EXPECT_FALSE(ResolveScenario(s, diags));
  ASSERT_EQ(diags.error_count(), 1) << diags.Format();
  EXPECT_EQ(diags.items()[0].message, "robot 'hrp4like' has no body or frame 'torsoo'");
  EXPECT_EQ(diags.items()[0].hint.substr(0, 23), "did you mean 'torso'?");
}

}  // namespace
}  // namespace ukemi
