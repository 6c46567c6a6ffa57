#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/error.h"
#include "engine/robot/urdf_loader.h"
#include "tests/common/test_paths.h"

namespace ukemi {
namespace {

std::string ErrorOf(const std::string& name, const std::string& urdf) {
  const std::string path = test::WriteTempFile(name, urdf);
  try {
    LoadUrdf(path);
  } catch (const InputError& e) {
    std::string text = e.Format();
    // Make the message independent of the temp folder.
    for (size_t at; (at = text.find(path)) != std::string::npos;) text.replace(at, path.size(), name);
    return text;
  }
  return "no error";
}

const char* kLinkHead = R"(<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
)";

TEST(UrdfLoader, Hrp4likeHasTheDesignFigures) {
  const RobotDescription r = LoadUrdf(test::Hrp4likeUrdf());
  EXPECT_FALSE(r.fixed_base);
  EXPECT_EQ(r.JointNames().size(), 30u);
  EXPECT_NEAR(r.TotalMass(), 39.0, 1.0);
  for (const char* f : {"imu", "R_sole", "L_sole", "R_wrist", "L_wrist", "R_shoulder", "L_shoulder"})
    EXPECT_NE(r.FindFrame(f), nullptr) << f;
  size_t spheres = 0;
  for (const auto& b : r.bodies) spheres += b.collisions.size();
  EXPECT_EQ(spheres, 28u);
  const int knee = r.FindJoint("R_KNEE_P");
  ASSERT_GE(knee, 0);
  const auto& j = r.bodies[static_cast<size_t>(knee)].joint;
  EXPECT_NEAR(j.lower, 0.7 * M_PI / 180, 1e-6);
  EXPECT_NEAR(j.upper, 124.7 * M_PI / 180, 1e-6);
  EXPECT_NEAR(j.effort, 242.8, 1e-9);
}

TEST(UrdfLoader, Jvrc1LoadsAsItIs) {
  const RobotDescription r = LoadUrdf(test::Jvrc1Urdf());
  EXPECT_FALSE(r.fixed_base);
  // The massless root link is merged with PELVIS_S; sensors and wrist/ankle frames become frames.
  EXPECT_EQ(r.FindBody("PELVIS_S"), 0);
  for (const char* f : {"gsensor", "r_ankle", "l_wrist", "rcamera"}) EXPECT_NE(r.FindFrame(f), nullptr) << f;
  // Finger mimic joints are locked (8 per hand? 5 mimic per hand) and their master kept.
  EXPECT_EQ(r.locked_mimics.size(), 10u);
  EXPECT_GE(r.FindJoint("R_UTHUMB"), 0);
  EXPECT_LT(r.FindJoint("R_LTHUMB"), 0);
  // Every body has a positive mass; every collision mesh became spheres.
  for (const auto& b : r.bodies) EXPECT_GT(b.mass, 0) << b.name;
  const int foot = r.FindBody("R_ANKLE_P_S");
  ASSERT_GE(foot, 0);
  EXPECT_GE(r.bodies[static_cast<size_t>(foot)].collisions.size(), 4u);
  EXPECT_FALSE(r.bodies[static_cast<size_t>(foot)].visuals.empty());
}

TEST(UrdfLoader, MissingFile) {
  try {
    LoadUrdf("/nonexistent/robot.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.Format(),
              "/nonexistent/robot.urdf: error: cannot open URDF file '/nonexistent/robot.urdf': no such file\n"
              "  hint: robot paths are relative to the scenario file, then to robots/\n");
  }
}

TEST(UrdfLoader, MalformedXml) {
  EXPECT_EQ(ErrorOf("malformed.urdf", "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n"),
            "malformed.urdf:3:1: error: malformed XML: Error reading end tag.\n"
            "  </robot>\n"
            "  ^\n");
}

TEST(UrdfLoader, UnknownJointType) {
  EXPECT_EQ(ErrorOf("joint_type.urdf", std::string(kLinkHead) +
                    "  <link name=\"b\"/>\n"
                    "  <joint name=\"j\" type=\"hinge\"><parent link=\"base\"/><child link=\"b\"/></joint>\n"
                    "</robot>\n"),
            "joint_type.urdf:7:24: error: unknown joint type 'hinge' for joint 'j'\n"
            "    <joint name=\"j\" type=\"hinge\"><parent link=\"base\"/><child link=\"b\"/></joint>\n"
            "                         ^~~~~~~\n"
            "  hint: expected revolute, continuous, prismatic or fixed\n");
}

TEST(UrdfLoader, NonPositiveMass) {
  EXPECT_EQ(ErrorOf("mass.urdf", "<robot name=\"m\">\n  <link name=\"a\">\n    <inertial>\n"
                    "      <mass value=\"-2\"/>\n"
                    "      <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>\n"
                    "    </inertial>\n  </link>\n</robot>\n"),
            "mass.urdf:4:20: error: link 'a' has a non-positive mass (-2 kg)\n"
            "        <mass value=\"-2\"/>\n"
            "                     ^~\n"
            "  hint: masses must be > 0; remove <inertial> for a massless frame\n");
}

TEST(UrdfLoader, ImpossibleInertia) {
  const std::string e = ErrorOf("inertia.urdf", "<robot name=\"m\">\n  <link name=\"a\">\n    <inertial>\n"
                                "      <mass value=\"1\"/>\n"
                                "      <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"/>\n"
                                "    </inertial>\n  </link>\n</robot>\n");
  EXPECT_EQ(e.substr(0, e.find('\n')), "inertia.urdf:5:7: error: link 'a' has a physically impossible inertia");
}

TEST(UrdfLoader, MissingMesh) {
  const std::string e = ErrorOf("mesh.urdf", std::string(kLinkHead) +
                                "  <link name=\"b\"><visual><geometry><mesh filename=\"package://nowhere/m.stl\"/></geometry></visual></link>\n"
                                "  <joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"b\"/></joint>\n"
                                "</robot>\n");
  EXPECT_NE(e.find("mesh.urdf:6:52: error: link 'b': mesh file 'package://nowhere/m.stl' not found"), std::string::npos) << e;
}

const char* kLinkB =
    "  <link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" "
    "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n";

// urdfdom rejects these with its own text and no position ("Joint [j] is of type REVOLUTE but
// it does not specify limits", "Failed to build tree: child link [shin] of joint [j] not
// found"); the loader finds them first and points at them.
TEST(UrdfLoader, RevoluteWithoutLimit) {
  EXPECT_EQ(
      ErrorOf("limit.urdf", std::string(kLinkHead) + kLinkB +
                                "  <joint name=\"j\" type=\"revolute\"><parent "
                                "link=\"base\"/><child link=\"b\"/></joint>\n"
                                "</robot>\n"),
      "limit.urdf:7:3: error: revolute joint 'j' has no <limit>\n"
      "    <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"b\"/></joint>\n"
      "    ^~~~~~\n"
      "  hint: expected <limit lower=\"-1.57\" upper=\"1.57\" effort=\"50\" velocity=\"5\"/> "
      "(rad, N*m, rad/s) inside <joint>\n");
}

TEST(UrdfLoader, PrismaticWithoutLimit) {
  EXPECT_EQ(
      ErrorOf("slider.urdf", std::string(kLinkHead) + kLinkB +
                                 "  <joint name=\"s\" type=\"prismatic\">\n"
                                 "    <parent link=\"base\"/><child link=\"b\"/>\n"
                                 "  </joint>\n"
                                 "</robot>\n"),
      "slider.urdf:7:3: error: prismatic joint 's' has no <limit>\n"
      "    <joint name=\"s\" type=\"prismatic\">\n"
      "    ^~~~~~\n"
      "  hint: expected <limit lower=\"-0.1\" upper=\"0.1\" effort=\"100\" velocity=\"0.5\"/> "
      "(m, N, m/s) inside <joint>\n");
}

TEST(UrdfLoader, ChildLinkThatDoesNotExist) {
  EXPECT_EQ(ErrorOf("child.urdf", std::string(kLinkHead) + kLinkB +
                                      "  <joint name=\"j\" type=\"fixed\">\n"
                                      "    <parent link=\"base\"/>\n"
                                      "    <child link=\"shin\"/>\n"
                                      "  </joint>\n"
                                      "</robot>\n"),
            "child.urdf:9:17: error: joint 'j': child link 'shin' does not exist\n"
            "      <child link=\"shin\"/>\n"
            "                  ^~~~~~\n"
            "  hint: expected one of the file's links: base, b\n");
}

TEST(UrdfLoader, ParentLinkMissingOrUnknown) {
  EXPECT_EQ(
      ErrorOf("parent.urdf", std::string(kLinkHead) + kLinkB +
                                 "  <joint name=\"j\" type=\"fixed\"><parent "
                                 "link=\"torso\"/><child link=\"b\"/></joint>\n"
                                 "  <joint name=\"k\" type=\"fixed\"><child link=\"b\"/></joint>\n"
                                 "</robot>\n"),
      "parent.urdf:7:45: error: joint 'j': parent link 'torso' does not exist\n"
      "    <joint name=\"j\" type=\"fixed\"><parent link=\"torso\"/><child link=\"b\"/></joint>\n"
      "                                              ^~~~~~~\n"
      "  hint: expected one of the file's links: base, b\n"
      "parent.urdf:8:3: error: joint 'k' has no parent link\n"
      "    <joint name=\"k\" type=\"fixed\"><child link=\"b\"/></joint>\n"
      "    ^\n"
      "  hint: expected <parent link=\"LINK\"/> inside <joint>\n");
}

TEST(UrdfLoader, LimitWithoutEffortOrWithAWord) {
  EXPECT_EQ(
      ErrorOf(
          "effort.urdf",
          std::string(kLinkHead) + kLinkB +
              "  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"b\"/>\n"
              "    <limit lower=\"0\" upper=\"one\" velocity=\"1\"/>\n"
              "  </joint>\n"
              "</robot>\n"),
      "effort.urdf:8:28: error: joint 'j': limit upper 'one' is not a number\n"
      "      <limit lower=\"0\" upper=\"one\" velocity=\"1\"/>\n"
      "                             ^~~~~\n"
      "  hint: expected <limit lower=\"-1.57\" upper=\"1.57\" effort=\"50\" velocity=\"5\"/> "
      "(rad, N*m, rad/s)\n"
      "effort.urdf:8:5: error: joint 'j': <limit> has no effort\n"
      "      <limit lower=\"0\" upper=\"one\" velocity=\"1\"/>\n"
      "      ^\n"
      "  hint: expected <limit lower=\"-1.57\" upper=\"1.57\" effort=\"50\" velocity=\"5\"/> "
      "(rad, N*m, rad/s)\n");
}

TEST(UrdfLoader, PostureUnknownJoint) {
  const RobotDescription r = LoadUrdf(test::Hrp4likeUrdf());
  const std::string path = test::WriteTempFile("posture.txt", "# c\nR_KNEE_P 0.5\nR_KNEE 0.1\n");
  try {
    LoadPosture(path, r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.Format().find(":3:1: error: unknown joint 'R_KNEE' for robot 'hrp4like'"), std::string::npos) << e.Format();
  }
  const auto p = LoadPosture(test::SourceDir() + "/robots/hrp4like/half_sitting.txt", r);
  EXPECT_NEAR(p.at("R_KNEE_P"), 41.3 * M_PI / 180, 1e-3);
}

}  // namespace
}  // namespace ukemi
