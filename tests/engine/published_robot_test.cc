// What robots publish besides the URDF: an SRDF's group states and <rotor_params>, an MJCF
// file's joint armature with its <default> classes (docs/robots.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/common/error.h"
#include "engine/robot/mjcf_armature.h"
#include "engine/robot/srdf.h"
#include "engine/robot/urdf_loader.h"
#include "tests/common/test_paths.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;

std::string TalosUrdf() {
  return test::SharedDir() +
         "/robots/example-robot-data/robots/talos_data/robots/talos_reduced.urdf";
}
std::string TalosSrdf() {
  return test::SharedDir() + "/robots/example-robot-data/robots/talos_data/srdf/talos.srdf";
}
std::string ArmUrdf() { return test::SourceDir() + "/tests/engine/fixtures/arm_mjcf/arm.urdf"; }
std::string ArmMjcf() { return test::SourceDir() + "/tests/engine/fixtures/arm_mjcf/arm.xml"; }

const RobotDescription& Talos() {
  static const RobotDescription robot = LoadUrdf(TalosUrdf());
  return robot;
}

/// The formatted error of `f`, with `path` shown as `name`; "no error" if none.
template <typename F>
std::string ErrorOf(F f, const std::string& path, const std::string& name) {
  try {
    f();
  } catch (const InputError& e) {
    std::string text = e.Format();
    for (size_t at; (at = text.find(path)) != std::string::npos;)
      text.replace(at, path.size(), name);
    return text;
  }
  return "no error";
}

TEST(Srdf, TalosHalfSitting) {
  const std::vector<SrdfJointValue> values =
      ReadSrdfGroupState(TalosSrdf(), "half_sitting", Talos(), {}, "");
  // 30 joints; root_joint (7 values, the free-flyer) is the scenario's to place.
  ASSERT_EQ(values.size(), 30u);
  std::map<std::string, double> q;
  for (const SrdfJointValue& v : values) q[v.joint] = v.value;
  EXPECT_EQ(q.count("root_joint"), 0u);
  EXPECT_DOUBLE_EQ(q.at("leg_left_4_joint"), 0.859395);
  EXPECT_DOUBLE_EQ(q.at("arm_right_1_joint"), -0.25847);
  EXPECT_DOUBLE_EQ(q.at("torso_2_joint"), 0.006761);
  const SrdfJointValue& first = values.front();
  EXPECT_EQ(first.joint, "arm_left_1_joint");
  EXPECT_EQ(first.where.line, 105);
}

TEST(Srdf, UnknownGroupStateListsTheStates) {
  const SourceLocation at{"t.fall", 1, 11, 5};
  EXPECT_EQ(
      ErrorOf([&] { ReadSrdfGroupState(TalosSrdf(), "stand", Talos(), at, "posture x stand"); },
              TalosSrdf(), "talos.srdf"),
      "t.fall:1:11: error: SRDF 'talos.srdf' has no group state 'stand'\n"
      "  posture x stand\n"
      "            ^~~~~\n"
      "  hint: its group states: half_sitting\n");
}

TEST(Srdf, UnknownJointAndBadValueAtTheirLines) {
  const std::string path =
      test::WriteTempFile("bad.srdf",
                          "<robot name=\"talos\">\n  <group_state name=\"s\" group=\"all\">\n"
                          "    <joint name=\"knee\" value=\"0.1\"/>\n"
                          "    <joint name=\"leg_left_4_joint\" value=\"a\"/>\n"
                          "    <joint name=\"root_joint\" value=\"0 0 1 0 0 0 1\"/>\n"
                          "  </group_state>\n</robot>\n");
  EXPECT_EQ(ErrorOf([&] { ReadSrdfGroupState(path, "s", Talos(), {}, ""); }, path, "bad.srdf"),
            "bad.srdf:3:17: error: unknown joint 'knee' for robot 'talos'\n"
            "      <joint name=\"knee\" value=\"0.1\"/>\n"
            "                  ^~~~~~\n"
            "  hint: a group state's joints are the URDF's movable joints\n"
            "bad.srdf:4:5: error: joint 'leg_left_4_joint': expected value=\"Q\", one number (rad "
            "or m)\n"
            "      <joint name=\"leg_left_4_joint\" value=\"a\"/>\n"
            "      ^\n");
}

TEST(Srdf, FoundBesideTheUrdfByRobotName) {
  EXPECT_EQ(FindRobotSrdf(Talos()), fs::path(TalosSrdf()).lexically_normal().string());
  RobotDescription arm = LoadUrdf(ArmUrdf());
  EXPECT_EQ(FindRobotSrdf(arm), "");
}

TEST(Srdf, RotorParamsAreReflectedInertia) {
  RobotDescription r = Talos();
  ASSERT_EQ(ApplySrdfRotorParams(TalosSrdf(), r), 30);
  for (const char* joint : {"leg_left_4_joint", "arm_right_7_joint", "torso_1_joint"}) {
    const JointDescription& j = r.bodies[static_cast<size_t>(r.FindJoint(joint))].joint;
    // mass="1e-5" (the rotor inertia, as Pinocchio reads it) × gear_ratio 100².
    EXPECT_NEAR(j.armature, 1e-5 * 100 * 100, 1e-15) << joint;
    EXPECT_EQ(j.armature_source, TalosSrdf() + " <rotor_params>");
  }
  // The grippers are not in <rotor_params>.
  const JointDescription& g =
      r.bodies[static_cast<size_t>(r.FindJoint("gripper_left_joint"))].joint;
  EXPECT_EQ(g.armature, 0);
  EXPECT_EQ(g.armature_source, "");
}

TEST(Srdf, RotorInertiaFileWinsOverRotorParams) {
  RobotDescription r = Talos();
  JointDescription& knee = r.bodies[static_cast<size_t>(r.FindJoint("leg_left_4_joint"))].joint;
  knee.armature = 0.5;
  knee.armature_source = "rotor_inertia.txt";
  EXPECT_EQ(ApplySrdfRotorParams(TalosSrdf(), r), 29);
  EXPECT_EQ(knee.armature, 0.5);
  EXPECT_EQ(knee.armature_source, "rotor_inertia.txt");
}

TEST(Srdf, BadRotorParams) {
  const std::string path = test::WriteTempFile(
      "rotor.srdf",
      "<robot name=\"talos\">\n  <rotor_params>\n"
      "    <joint name=\"leg_left_4_joint\" mass=\"-1\" gear_ratio=\"100\"/>\n"
      "    <joint name=\"leg_left_9_joint\" mass=\"1e-5\" gear_ratio=\"100\"/>\n"
      "  </rotor_params>\n</robot>\n");
  RobotDescription r = Talos();
  EXPECT_EQ(ErrorOf([&] { ApplySrdfRotorParams(path, r); }, path, "rotor.srdf"),
            "rotor.srdf:3:5: error: joint 'leg_left_4_joint': expected mass=\"J\" (rotor inertia, "
            "kg*m^2, >= 0) and gear_ratio=\"N\"\n"
            "      <joint name=\"leg_left_4_joint\" mass=\"-1\" gear_ratio=\"100\"/>\n"
            "      ^\n"
            "rotor.srdf:4:17: error: unknown joint 'leg_left_9_joint' for robot 'talos'\n"
            "      <joint name=\"leg_left_9_joint\" mass=\"1e-5\" gear_ratio=\"100\"/>\n"
            "                  ^~~~~~~~~~~~~~~~~~\n"
            "  hint: rotor_params name the URDF's movable joints\n");
}

TEST(Mjcf, ArmatureByClassChildclassAndJoint) {
  RobotDescription r = LoadUrdf(ArmUrdf());
  ASSERT_EQ(ApplyMjcfArmature(ArmMjcf(), r), 5);
  auto armature = [&](const char* joint) {
    return r.bodies[static_cast<size_t>(r.FindJoint(joint))].joint.armature;
  };
  EXPECT_DOUBLE_EQ(armature("shoulder"), 0.5);  // Its own attribute over the childclass.
  EXPECT_DOUBLE_EQ(armature("elbow"), 0.2);     // The enclosing body's childclass.
  EXPECT_DOUBLE_EQ(armature("wrist"), 0.2);     // A class inheriting from its parent class.
  EXPECT_DOUBLE_EQ(armature("finger"), 0.003);  // Its class over the childclass.
  EXPECT_DOUBLE_EQ(armature("spare"), 0.01);    // The top-level default.
  EXPECT_DOUBLE_EQ(armature("tool"), 0);        // Not in the MJCF.
  EXPECT_EQ(r.bodies[static_cast<size_t>(r.FindJoint("elbow"))].joint.armature_source, ArmMjcf());
  EXPECT_EQ(r.bodies[static_cast<size_t>(r.FindJoint("tool"))].joint.armature_source, "");
}

TEST(Mjcf, Errors) {
  const std::string path = test::WriteTempFile(
      "bad.xml",
      "<mujoco>\n  <default><default class=\"a\"><joint armature=\"x\"/></default></default>\n"
      "  <worldbody>\n    <body childclass=\"b\"/>\n"
      "    <body><joint name=\"nope\"/><freejoint/><joint name=\"free\" type=\"free\"/></body>\n"
      "  </worldbody>\n</mujoco>\n");
  RobotDescription r = LoadUrdf(ArmUrdf());
  EXPECT_EQ(
      ErrorOf([&] { ApplyMjcfArmature(path, r); }, path, "bad.xml"),
      "bad.xml:2:47: error: armature 'x' is not a number >= 0\n"
      "    <default><default class=\"a\"><joint armature=\"x\"/></default></default>\n"
      "                                                ^~~\n"
      "  hint: expected armature=\"0.1\" (kg*m^2, or kg for a slide joint)\n"
      "bad.xml:4:22: error: unknown default class 'b'\n"
      "      <body childclass=\"b\"/>\n"
      "                       ^~~\n"
      "  hint: classes defined: a, main\n"
      "bad.xml:5:23: error: unknown joint 'nope' for robot 'arm'\n"
      "      <body><joint name=\"nope\"/><freejoint/><joint name=\"free\" type=\"free\"/></body>\n"
      "                        ^~~~~~\n"
      "  hint: the MJCF must be of the same robot: its joints named as the URDF's movable "
      "joints\n");
  const std::string urdf = test::WriteTempFile("not_mjcf.xml", "<robot name=\"x\"/>\n");
  EXPECT_EQ(ErrorOf([&] { ApplyMjcfArmature(urdf, r); }, urdf, "not_mjcf.xml"),
            "not_mjcf.xml:1:1: error: expected a <mujoco> root element (an MJCF file)\n"
            "  <robot name=\"x\"/>\n"
            "  ^\n");
}

}  // namespace
}  // namespace ukemi
