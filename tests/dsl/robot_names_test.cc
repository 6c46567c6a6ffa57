// Names a scenario uses on its robot: checked against a robot built by hand (CheckRobotNames),
// then through ResolveScenario with the real robots (LoadUrdf, LoadPosture).
#include "dsl/robot_names.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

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
  r.bodies[4].merged_links = {"visor"};
  // Collision geometry on the torso and the shank (with its merged foot) only.
  r.bodies[1].collisions = {CollisionSphere{"torso_c", Eigen::Vector3d::Zero(), 0.1}};
  r.bodies[2].collisions = {CollisionSphere{"shank_c", Eigen::Vector3d::Zero(), 0.05}};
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
            "slide, head, visor, R_sole, imu\n");
}

TEST(RobotNames, UnknownContactBodyIsNotAFrame) {
  EXPECT_EQ(NameErrors("expect first contact on {R_sole, L_foot}\n"),
            "t.fall:2:26: error: robot 'hand' has no body 'R_sole'\n"
            "  expect first contact on {R_sole, L_foot}\n"
            "                           ^~~~~~\n"
            "  hint: bodies: waist, torso, R_shank, R_foot, slide, head, visor\n"
            "t.fall:2:34: error: robot 'hand' has no body 'L_foot'\n"
            "  expect first contact on {R_sole, L_foot}\n"
            "                                   ^~~~~~\n"
            "  hint: did you mean 'R_foot'? bodies: waist, torso, R_shank, R_foot, slide, head, "
            "visor\n");
}

TEST(RobotNames, ContactBodyWithoutCollisionGeometry) {
  // `max contact force` on a body that touches nothing measured "-" and failed after the run.
  EXPECT_EQ(NameErrors("expect max contact force on head < 100 N\n"),
            "t.fall:2:29: error: body 'head' of robot 'hand' has no collision geometry: it never "
            "touches anything, so it has no contacts to measure\n"
            "  expect max contact force on head < 100 N\n"
            "                              ^~~~\n"
            "  hint: bodies with collision geometry: torso, R_shank\n");
}

TEST(RobotNames, FirstContactSetNeedsCollisionGeometry) {
  // R_foot is merged into R_shank, which has geometry; visor is merged into head, which has none.
  EXPECT_EQ(NameErrors("expect first contact on {R_foot, visor}\n"),
            "t.fall:2:34: error: body 'visor' (merged into 'head') of robot 'hand' has no "
            "collision geometry: it never touches anything, so it has no contacts to measure\n"
            "  expect first contact on {R_foot, visor}\n"
            "                                   ^~~~~\n"
            "  hint: bodies with collision geometry: torso, R_shank\n");
}

TEST(RobotNames, PushOnABodyWithoutCollisionGeometryIsFine) {
  EXPECT_EQ(NameErrors("push head force (1, 0, 0) N at 1 s for 0.1 s\n"), "");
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

TEST(Resolve, NoCollisionGeometryOnTheRealRobot) {
  Scenario s = MustParseFile(
      "robot \"hrp4like/hrp4like.urdf\"\n"
      "expect max contact force on neck_y_link < 400 N\n");
  DiagnosticList diags;
  EXPECT_FALSE(ResolveScenario(s, diags));
  ASSERT_EQ(diags.error_count(), 1) << diags.Format();
  EXPECT_EQ(diags.items()[0].message,
            "body 'neck_y_link' of robot 'hrp4like' has no collision geometry: it never touches "
            "anything, so it has no contacts to measure");
  EXPECT_EQ(diags.items()[0].where.line, 2);
  EXPECT_EQ(diags.items()[0].where.column, 29);
  EXPECT_EQ(diags.items()[0].hint,
            "bodies with collision geometry: waist, torso, L_upper_arm, L_forearm, L_hand, head, "
            "R_upper_arm, R_forearm, R_hand, L_thigh, L_shank, L_foot, R_thigh, R_shank, R_foot");
}

/// The diagnostics of ResolveScenario on `text` (which must parse), formatted.
std::string ResolveErrors(const std::string& text,
                          const ParseOptions& options = dsl_test::Options(),
                          const std::string& file = "t.fall") {
  dsl_test::Parsed p = dsl_test::Parse(text, options, file);
  EXPECT_TRUE(p.scenario) << p.text();
  if (!p.scenario) return p.text();
  DiagnosticList diags;
  const bool resolved = ResolveScenario(*p.scenario, diags).has_value();
  EXPECT_EQ(resolved, !diags.has_errors());
  return diags.Format();
}

const std::string kKneeHint =
    "  hint: the URDF limits R_KNEE_P to [0.0122173048 rad, 2.17642558 rad]; start it within "
    "them (a joint that starts beyond its stop is thrown back by the stop)\n";

TEST(Resolve, JointStartsOutsideItsLimits) {
  EXPECT_EQ(ResolveErrors("robot \"hrp4like/hrp4like.urdf\" posture half_sitting\n"
                          "joint R_KNEE_P = 150 deg\n"),
            "t.fall:2:18: error: joint 'R_KNEE_P' starts at 150 deg, outside its limits [0.7 deg, "
            "124.7 deg]\n"
            "  joint R_KNEE_P = 150 deg\n"
            "                   ^~~~~~~\n" +
                kKneeHint);
}

TEST(Resolve, SetJointOutsideItsLimits) {
  // Checked "ok" before, then the run crawled for minutes.
  ParseOptions o = dsl_test::Options();
  o.overrides = {{"joint.R_KNEE_P", "1e9 deg"}};
  EXPECT_EQ(ResolveErrors("robot \"hrp4like/hrp4like.urdf\" posture half_sitting\n", o),
            "--set:1:16: error: joint 'R_KNEE_P' starts at 1e+09 deg, outside its limits [0.7 "
            "deg, 124.7 deg]\n"
            "  joint.R_KNEE_P=1e9 deg\n"
            "                 ^~~~~~~\n" +
                kKneeHint);
}

TEST(Resolve, JointAtItsLimitsPasses) {
  EXPECT_EQ(ResolveErrors("robot \"hrp4like/hrp4like.urdf\"\njoint R_KNEE_P = 2.17642558 rad\n"
                          "joint L_KNEE_P = 0.0122173048 rad\n"),
            "");
}

TEST(Resolve, PostureFileOutsideTheLimits) {
  dsl_test::TempDir dir;
  std::ifstream urdf(dsl_test::kRobots + "/hrp4like/hrp4like.urdf");
  std::stringstream text;
  text << urdf.rdbuf();
  dir.Write("bot/hrp4like.urdf", text.str());
  dir.Write("bot/bent.txt", "# too bent\nR_HIP_P -0.38\nR_KNEE_P 3.0\n");
  const std::string scene = dir.path() + "/s.fall";
  EXPECT_EQ(ResolveErrors("robot \"bot/hrp4like.urdf\" posture bent\n", dsl_test::Options(), scene),
            dir.path() +
                "/bot/bent.txt:3:1: error: joint 'R_KNEE_P' starts at 171.887 deg, "
                "outside its limits [0.7 deg, 124.7 deg]\n"
                "  R_KNEE_P 3.0\n"
                "  ^~~~~~~~\n" +
                kKneeHint + scene +
                ":1:35: note: posture 'bent' is chosen here\n"
                "  robot \"bot/hrp4like.urdf\" posture bent\n"
                "                                    ^~~~\n");
  // A `joint` line over the posture decides: the file's value no longer matters.
  EXPECT_EQ(ResolveErrors("robot \"bot/hrp4like.urdf\" posture bent\njoint R_KNEE_P = 30 deg\n",
                          dsl_test::Options(), scene),
            "");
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
