#include "engine/robot/urdf_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "engine/common/error.h"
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

const char* kImpossible =
    "<robot name=\"m\">\n  <link name=\"a\">\n    <inertial>\n"
    "      <mass value=\"1\"/>\n"
    "      <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"/>\n"
    "    </inertial>\n  </link>\n</robot>\n";

TEST(UrdfLoader, ImpossibleInertia) {
  // 'a' is the floating root: a moving body. The error names the clause that repairs it.
  EXPECT_EQ(ErrorOf("inertia.urdf", kImpossible),
            "inertia.urdf:5:7: error: link 'a' (the floating root) has a physically impossible "
            "inertia: principal moments (1, 1, 5) kg*m^2, the triangle inequality fails (the two "
            "smaller moments sum below the largest)\n"
            "        <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"5\"/>\n"
            "        ^\n"
            "  hint: write 'repair inertia' on the scenario's robot line (or --set "
            "robot.repair=inertia) to use the nearest valid inertia (docs/robots.md)\n");
}

TEST(UrdfLoader, RepairInertiaProjectsOntoTheTriangleInequality) {
  const std::string path = test::WriteTempFile("repair.urdf", kImpossible);
  UrdfOptions options;
  options.repair_inertia = true;
  const RobotDescription r = LoadUrdf(path, options);
  ASSERT_EQ(r.inertia_repairs.size(), 1u);
  const InertiaRepair& fix = r.inertia_repairs[0];
  EXPECT_EQ(fix.link, "a");
  EXPECT_EQ(fix.where.line, 5);
  EXPECT_NEAR(fix.before(2), 5, 1e-12);
  // (1, 1, 5): excess 3, each moment moved by 1 (a + b = c, plus the 1e-9 c margin).
  EXPECT_NEAR(fix.after(0), 2, 1e-8);
  EXPECT_NEAR(fix.after(1), 2, 1e-8);
  EXPECT_NEAR(fix.after(2), 4, 1e-8);
  EXPECT_NEAR(fix.max_change, 1, 1e-8);
  EXPECT_EQ(InertiaProblem(r.bodies[0].inertia), "");
  EXPECT_NEAR(r.bodies[0].inertia.trace(), 8, 1e-8);
}

TEST(UrdfLoader, RepairInertiaGivesAZeroTensorTheFloor) {
  EXPECT_EQ(InertiaProblem(Eigen::Matrix3d::Zero()), "the tensor is zero");
  // floor = 1e-3 * m * size^2 = 1e-3 * 2 * 0.5^2 on every axis.
  const Eigen::Matrix3d I = RepairInertia(Eigen::Matrix3d::Zero(), 2.0, 0.5);
  EXPECT_TRUE(I.isApprox(5e-4 * Eigen::Matrix3d::Identity(), 1e-12)) << I;
  // Negative moment: raised to the floor, the others kept.
  Eigen::Matrix3d N = Eigen::Vector3d(-1e-3, 1.0, 1.0).asDiagonal();
  EXPECT_NE(InertiaProblem(N), "");
  const Eigen::Matrix3d fixed = RepairInertia(N, 1.0, 1.0);
  EXPECT_NEAR(fixed(0, 0), 1e-3, 1e-12);
  EXPECT_NEAR(fixed(1, 1), 1.0, 1e-12);
  EXPECT_EQ(InertiaProblem(fixed), "");
}

TEST(UrdfLoader, ZeroInertiaOfAMovingBodyIsAnError) {
  const std::string e =
      ErrorOf("zero.urdf",
              std::string(kLinkHead) +
                  "  <link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"0\" ixy=\"0\" "
                  "ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>\n"
                  "  <joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child "
                  "link=\"b\"/></joint>\n"
                  "</robot>\n");
  EXPECT_EQ(e.substr(0, e.find('\n')),
            "zero.urdf:6:45: error: link 'b' (moved by joint 'j') has a physically impossible "
            "inertia: principal moments (0, 0, 0) kg*m^2, the tensor is zero");
}

TEST(UrdfLoader, MasslessMovingBodyIsAnError) {
  const std::string e =
      ErrorOf("massless.urdf",
              std::string(kLinkHead) +
                  "  <link name=\"b\"><inertial><mass value=\"0\"/><inertia ixx=\"0\" ixy=\"0\" "
                  "ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>\n"
                  "  <joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child "
                  "link=\"b\"/></joint>\n"
                  "</robot>\n");
  EXPECT_EQ(e.substr(0, e.find('\n')),
            "massless.urdf:6:41: error: link 'b' (moved by joint 'j') has no mass");
}

TEST(UrdfLoader, MasslessAndUnbalancedLinksOnFixedJointsAreValid) {
  // A 0 kg frame and a part violating the triangle inequality, both on fixed joints: merged into
  // 'base', whose inertia is valid. Both were errors at the link before.
  const std::string path = test::WriteTempFile(
      "fixed_parts.urdf",
      std::string(kLinkHead) +
          "  <link name=\"frame\"><inertial><mass value=\"0.0\"/><inertia ixx=\"0\" ixy=\"0\" "
          "ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>\n"
          "  <joint name=\"f\" type=\"fixed\"><parent link=\"base\"/><child "
          "link=\"frame\"/></joint>\n"
          "  <link name=\"part\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-5\" ixy=\"0\" "
          "ixz=\"0\" iyy=\"1e-5\" iyz=\"0\" izz=\"5e-5\"/></inertial></link>\n"
          "  <joint name=\"p\" type=\"fixed\"><parent link=\"base\"/><child "
          "link=\"part\"/></joint>\n"
          "</robot>\n");
  const RobotDescription r = LoadUrdf(path);
  ASSERT_EQ(r.bodies.size(), 1u);
  EXPECT_EQ(r.bodies[0].merged_links, (std::vector<std::string>{"frame", "part"}));
  EXPECT_NEAR(r.bodies[0].mass, 1.1, 1e-12);
  EXPECT_EQ(InertiaProblem(r.bodies[0].inertia), "");
  EXPECT_TRUE(r.inertia_repairs.empty());
}

TEST(UrdfLoader, TalosLoadsAsPublished) {
  // Four 0 kg frames (rgbd_*) and two gripper links that fail the triangle inequality hang on
  // fixed joints: `ukemi check` refused the robot with six errors before.
  const RobotDescription r = LoadUrdf(test::SharedDir() +
                                      "/robots/example-robot-data/robots/talos_data/robots/"
                                      "talos_reduced.urdf");
  EXPECT_EQ(r.name, "talos");
  EXPECT_FALSE(r.fixed_base);
  EXPECT_TRUE(r.inertia_repairs.empty());
  for (const char* link :
       {"rgbd_depth_frame", "rgbd_rgb_frame", "rgbd_depth_optical_frame", "rgbd_rgb_optical_frame",
        "gripper_left_motor_single_link", "gripper_right_motor_single_link"}) {
    const int b = r.FindBody(link);
    ASSERT_GE(b, 0) << link;
    EXPECT_NE(r.bodies[static_cast<size_t>(b)].name, link) << link << " is merged";
  }
  for (const BodyDescription& b : r.bodies) {
    EXPECT_GT(b.mass, 0) << b.name;
    EXPECT_EQ(InertiaProblem(b.inertia), "") << b.name;
  }
  EXPECT_GE(r.FindJoint("leg_left_4_joint"), 0);
  EXPECT_GE(r.FindJoint("gripper_left_joint"), 0);
}

TEST(UrdfLoader, RepairInertiaLeavesValidRobotsAlone) {
  UrdfOptions repair;
  repair.repair_inertia = true;
  for (const std::string& urdf :
       {test::Hrp4likeUrdf(), test::Jvrc1Urdf(),
        test::SharedDir() +
            "/robots/example-robot-data/robots/talos_data/robots/talos_reduced.urdf"}) {
    const RobotDescription plain = LoadUrdf(urdf), repaired = LoadUrdf(urdf, repair);
    EXPECT_TRUE(repaired.inertia_repairs.empty()) << urdf;
    ASSERT_EQ(plain.bodies.size(), repaired.bodies.size());
    for (size_t b = 0; b < plain.bodies.size(); ++b)
      EXPECT_EQ(plain.bodies[b].inertia, repaired.bodies[b].inertia) << plain.bodies[b].name;
  }
}

TEST(UrdfLoader, MissingMesh) {
  const std::string e = ErrorOf("mesh.urdf", std::string(kLinkHead) +
                                "  <link name=\"b\"><visual><geometry><mesh filename=\"package://nowhere/m.stl\"/></geometry></visual></link>\n"
                                "  <joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"b\"/></joint>\n"
                                "</robot>\n");
  EXPECT_NE(e.find("mesh.urdf:6:52: error: package 'nowhere' not found (1 mesh refers to it)"),
            std::string::npos)
      << e;
}

TEST(UrdfLoader, MissingPackageIsOneErrorListingWhereItLooked) {
  const std::string e = ErrorOf(
      "packages.urdf",
      std::string(kLinkHead) +
          "  <link name=\"b\"><visual><geometry><mesh "
          "filename=\"package://nowhere/m.stl\"/></geometry></visual>\n"
          "    <collision><geometry><mesh "
          "filename=\"package://nowhere/c.stl\"/></geometry></collision></link>\n"
          "  <link name=\"c\"><visual><geometry><mesh "
          "filename=\"package://nowhere/n.stl\"/></geometry></visual></link>\n"
          "  <joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"b\"/></joint>\n"
          "  <joint name=\"k\" type=\"fixed\"><parent link=\"base\"/><child link=\"c\"/></joint>\n"
          "</robot>\n");
  // One error for the package, not one per mesh (three before), at its first use.
  size_t errors = 0;
  for (size_t at = 0; (at = e.find(": error: ", at)) != std::string::npos; ++at) ++errors;
  EXPECT_EQ(errors, 1u) << e;
  EXPECT_EQ(e.substr(0, e.find('\n')),
            "packages.urdf:6:52: error: package 'nowhere' not found (3 meshes refer to it)");
  const std::string dir =
      std::filesystem::path(test::WriteTempFile("x", "")).parent_path().string();
  EXPECT_NE(e.find("hint: looked for a package.xml with <name>nowhere</name>, a folder named "
                   "'nowhere' or a subfolder 'nowhere' in: " +
                   dir + ", "),
            std::string::npos)
      << e;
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
