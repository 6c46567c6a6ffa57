// The robot line's clauses for what robots publish (docs/scenario-language.md, `robot`):
// `posture "FILE.srdf" STATE`, `repair inertia`, `armature from "FILE.xml"`: parsing, their
// errors with carets, and ResolveScenario on Talos and on small fixtures.
#include <gtest/gtest.h>

#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

const std::string kTalos =
    "robot \"example-robot-data/robots/talos_data/robots/talos_reduced.urdf\"";
const std::string kTalosSrdf = "\"example-robot-data/robots/talos_data/srdf/talos.srdf\"";
const std::string kArmMjcf = UKEMI_SOURCE_DIR "/tests/engine/fixtures/arm_mjcf/arm.xml";
const std::string kArmUrdf = UKEMI_SOURCE_DIR "/tests/engine/fixtures/arm_mjcf/arm.urdf";

TEST(PublishedRobot, ParsesTheClauses) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kTalos + " posture " + kTalosSrdf +
                      " half_sitting repair inertia armature from \"" + kArmMjcf + "\"\n");
  ASSERT_TRUE(p.scenario) << p.text();
  const Scenario& s = *p.scenario;
  ASSERT_TRUE(s.posture);
  EXPECT_EQ(s.posture->name, "half_sitting");
  EXPECT_EQ(s.posture->where.column, 135);
  EXPECT_EQ(s.posture_srdf,
            dsl_test::kSharedRobots + "/example-robot-data/robots/talos_data/srdf/talos.srdf");
  EXPECT_TRUE(s.world.robot.repair_inertia);
  EXPECT_EQ(s.world.robot.armature_file, kArmMjcf);
  // A posture file name as before: no SRDF.
  const Scenario plain = dsl_test::MustParse("robot posture half_sitting\n");
  EXPECT_EQ(plain.posture->name, "half_sitting");
  EXPECT_EQ(plain.posture_srdf, "");
  EXPECT_FALSE(plain.world.robot.repair_inertia);
}

TEST(PublishedRobot, SetKeys) {
  ParseOptions o = dsl_test::Options();
  o.overrides = {{"robot.repair", "inertia"}, {"robot.armature_from", "\"" + kArmMjcf + "\""}};
  const Scenario s = dsl_test::MustParse("", o);
  EXPECT_TRUE(s.world.robot.repair_inertia);
  EXPECT_EQ(s.world.robot.armature_file, kArmMjcf);
}

TEST(PublishedRobot, SrdfWithoutGroupState) {
  EXPECT_EQ(dsl_test::Errors("robot posture \"talos.srdf\"\n"),
            "t.fall:1:27: error: expected the name of one of the SRDF's group states after "
            "\"talos.srdf\", got end of line\n"
            "  robot posture \"talos.srdf\"\n"
            "                            ^\n"
            "  hint: posture \"talos.srdf\" half_sitting\n");
}

TEST(PublishedRobot, MissingSrdfAndMjcf) {
  EXPECT_EQ(dsl_test::Errors(dsl_test::kRobotLine +
                             "robot posture \"nowhere.srdf\" s armature from \"nowhere.xml\"\n"),
            "t.fall:2:15: error: cannot find SRDF file 'nowhere.srdf'\n"
            "  robot posture \"nowhere.srdf\" s armature from \"nowhere.xml\"\n"
            "                ^~~~~~~~~~~~~~\n"
            "  hint: looked in: ., " +
                dsl_test::kRobots + ", " + dsl_test::kSharedRobots +
                "\n"
                "t.fall:2:46: error: cannot find MJCF file 'nowhere.xml'\n"
                "  robot posture \"nowhere.srdf\" s armature from \"nowhere.xml\"\n"
                "                                               ^~~~~~~~~~~~~\n"
                "  hint: looked in: ., " +
                dsl_test::kRobots + ", " + dsl_test::kSharedRobots + "\n");
}

TEST(PublishedRobot, RepairTakesInertiaOnly) {
  EXPECT_EQ(dsl_test::Errors(dsl_test::kRobotLine + "robot repair mass\n"),
            "t.fall:2:14: error: unknown what to repair 'mass'\n"
            "  robot repair mass\n"
            "               ^~~~\n"
            "  hint: what to repairs: inertia\n");
}

TEST(PublishedRobot, ArmatureFromNeedsAQuotedPath) {
  EXPECT_EQ(dsl_test::Errors(dsl_test::kRobotLine + "robot armature from arm\n"),
            "t.fall:2:21: error: expected a quoted string, got 'arm'\n"
            "  robot armature from arm\n"
            "                      ^~~\n"
            "  hint: write it in quotes: \"arm\"\n");
}

/// ResolveScenario on `text`: the robot (nullopt on errors) and the formatted diagnostics.
std::pair<std::optional<RobotDescription>, std::string> Resolve(const std::string& text,
                                                                Scenario* out = nullptr) {
  dsl_test::Parsed p = dsl_test::Parse(text);
  EXPECT_TRUE(p.scenario) << p.text();
  if (!p.scenario) return {std::nullopt, p.text()};
  DiagnosticList diags;
  auto robot = ResolveScenario(*p.scenario, diags);
  if (out) *out = *p.scenario;
  return {std::move(robot), diags.Format()};
}

TEST(PublishedRobot, TalosPostureAndRotorInertiaFromItsSrdf) {
  Scenario s;
  const auto [robot, text] = Resolve(kTalos + " posture " + kTalosSrdf + " half_sitting\n", &s);
  ASSERT_TRUE(robot) << text;
  EXPECT_EQ(text, "");
  EXPECT_EQ(s.world.robot.posture.size(), 30u);
  EXPECT_DOUBLE_EQ(s.world.robot.posture.at("leg_right_3_joint"), -0.411354);
  const JointDescription& knee =
      robot->bodies[static_cast<size_t>(robot->FindJoint("leg_right_4_joint"))].joint;
  EXPECT_NEAR(knee.armature, 0.1, 1e-15);
  // No rotor_inertia.txt, but armature: the note that there is none is gone.
  for (const Diagnostic& d : robot->warnings)
    EXPECT_EQ(d.message.find("no rotor_inertia"), std::string::npos);
}

TEST(PublishedRobot, TalosRotorInertiaWithoutAPosture) {
  // The SRDF beside the URDF (../srdf/talos.srdf, <robot name="talos">) is found by itself.
  const auto [robot, text] = Resolve(kTalos + "\n");
  ASSERT_TRUE(robot) << text;
  EXPECT_NEAR(
      robot->bodies[static_cast<size_t>(robot->FindJoint("arm_left_1_joint"))].joint.armature, 0.1,
      1e-15);
}

TEST(PublishedRobot, UnknownGroupStateAtTheScenario) {
  const auto [robot, text] = Resolve(kTalos + " posture " + kTalosSrdf + " half_siting\n");
  EXPECT_FALSE(robot);
  EXPECT_EQ(text, "t.fall:1:135: error: SRDF '" + dsl_test::kSharedRobots +
                      "/example-robot-data/robots/talos_data/srdf/talos.srdf' has no group state "
                      "'half_siting'\n"
                      "  " +
                      kTalos + " posture " + kTalosSrdf + " half_siting\n" + std::string(136, ' ') +
                      "^~~~~~~~~~~\n"
                      "  hint: its group states: half_sitting\n");
}

TEST(PublishedRobot, GroupStateValueOutsideItsLimitsAtTheSrdfLine) {
  dsl_test::TempDir dir;
  const std::string srdf =
      dir.Write("talos.srdf",
                "<robot name=\"talos\">\n  <group_state name=\"deep\" group=\"all\">\n"
                "    <joint name=\"leg_left_4_joint\" value=\"5\"/>\n  </group_state>\n</robot>\n");
  const auto [robot, text] = Resolve(kTalos + " posture \"" + srdf + "\" deep\n");
  EXPECT_FALSE(robot);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            srdf +
                ":3:17: error: joint 'leg_left_4_joint' starts at 286.479 deg, outside its "
                "limits [0 deg, 150 deg]");
  EXPECT_NE(text.find("t.fall:1:" + std::to_string(kTalos.size() + 13 + srdf.size()) +
                      ": note: posture 'deep' is chosen here"),
            std::string::npos)
      << text;
}

TEST(PublishedRobot, ArmatureFromMjcfOverRotorFiles) {
  Scenario s;
  const auto [robot, text] = Resolve("robot \"" + kArmUrdf + "\" armature from \"" + kArmMjcf +
                                         "\"\njoint spare armature 0.7 kg*m^2\n",
                                     &s);
  ASSERT_TRUE(robot) << text;
  EXPECT_DOUBLE_EQ(robot->bodies[static_cast<size_t>(robot->FindJoint("elbow"))].joint.armature,
                   0.2);
  EXPECT_DOUBLE_EQ(s.world.robot.armature.at("spare"), 0.7);
}

TEST(PublishedRobot, RepairInertiaWarnsAtTheLink) {
  dsl_test::TempDir dir;
  const std::string urdf = dir.Write(
      "bad.urdf",
      "<robot name=\"m\">\n  <link name=\"a\">\n    <inertial>\n      <mass value=\"1\"/>\n"
      "      <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"/>\n"
      "    </inertial>\n  </link>\n</robot>\n");
  const auto [refused, error] = Resolve("robot \"" + urdf + "\"\n");
  EXPECT_FALSE(refused);
  EXPECT_NE(error.find(urdf + ":5:7: error: link 'a' (the floating root) has a physically "
                              "impossible inertia"),
            std::string::npos)
      << error;
  const auto [robot, text] = Resolve("robot \"" + urdf + "\" repair inertia\n");
  ASSERT_TRUE(robot) << text;
  EXPECT_EQ(text,
            urdf +
                ":5:7: warning: repair inertia: link 'a' (the triangle inequality fails "
                "(the two smaller moments sum below the largest)): principal moments (1, 1, 5) "
                "-> (2, 2, 4) kg*m^2, largest change 1 kg*m^2\n"
                "        <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"/>\n"
                "        ^\n");
  ASSERT_EQ(robot->inertia_repairs.size(), 1u);
}

TEST(PublishedRobot, PostureFileByPath) {
  // `posture "FILE.txt"`: a posture file by path, found like the URDF (here in robots/).
  const Scenario s = dsl_test::MustParse("robot posture \"hrp4like/half_sitting.txt\"\n");
  ASSERT_TRUE(s.posture);
  EXPECT_EQ(s.posture_file, dsl_test::kRobots + "/hrp4like/half_sitting.txt");
  EXPECT_EQ(s.posture_srdf, "");
  const auto [robot, text] =
      Resolve(dsl_test::kRobotLine + "robot posture \"hrp4like/half_sitting.txt\"\n");
  ASSERT_TRUE(robot) << text;
  Scenario by_name, by_path;
  Resolve(dsl_test::kRobotLine + "robot posture half_sitting\n", &by_name);
  Resolve(dsl_test::kRobotLine + "robot posture \"hrp4like/half_sitting.txt\"\n", &by_path);
  EXPECT_EQ(by_name.world.robot.posture, by_path.world.robot.posture);
  EXPECT_DOUBLE_EQ(by_path.world.robot.posture.at("R_KNEE_P"), 0.720821);
}

TEST(PublishedRobot, MissingPostureFileAndFallControllerFile) {
  EXPECT_EQ(dsl_test::Errors(dsl_test::kRobotLine +
                             "robot posture \"no.txt\" fall controller \"no_fc.txt\"\n"),
            "t.fall:2:15: error: cannot find posture file 'no.txt'\n"
            "  robot posture \"no.txt\" fall controller \"no_fc.txt\"\n"
            "                ^~~~~~~~\n"
            "  hint: looked in: ., " +
                dsl_test::kRobots + ", " + dsl_test::kSharedRobots +
                "\n"
                "t.fall:2:40: error: cannot find fall-controller file 'no_fc.txt'\n"
                "  robot posture \"no.txt\" fall controller \"no_fc.txt\"\n"
                "                                         ^~~~~~~~~~~\n"
                "  hint: looked in: ., " +
                dsl_test::kRobots + ", " + dsl_test::kSharedRobots + "\n");
}

TEST(PublishedRobot, FallControllerFileByPath) {
  const Scenario s = dsl_test::MustParse("robot fall controller \"jvrc1/fall_controller.txt\"\n");
  EXPECT_EQ(s.world.robot.fall_controller_file, dsl_test::kRobots + "/jvrc1/fall_controller.txt");
  ParseOptions o = dsl_test::Options();
  o.overrides = {{"robot.fall_controller", "\"hrp4like/fall_controller.txt\""}};
  EXPECT_EQ(dsl_test::MustParse("", o).world.robot.fall_controller_file,
            dsl_test::kRobots + "/hrp4like/fall_controller.txt");
  EXPECT_EQ(dsl_test::Errors(dsl_test::kRobotLine + "robot fall controller fc\n"),
            "t.fall:2:23: error: expected a quoted string, got 'fc'\n"
            "  robot fall controller fc\n"
            "                        ^~\n"
            "  hint: write it in quotes: \"fc\"\n");
}

}  // namespace
}  // namespace ukemi
