// Joint armature (reflected rotor inertia) through the World: the 1-DoF pendulum's period, the
// mass matrix the controller sees, free-flight momentum, the robots' actuator files, and no
// servo chatter in free fall.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "engine/common/error.h"
#include "engine/model/robot_model.h"
#include "engine/robot/joint_table.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/world_fixtures.h"

namespace ukemi {
namespace {

constexpr double kMass = 2.0, kLength = 0.8, kIyy = 0.01;  // Bob [kg], rod [m], bob's own I.

/// A fixed-base pendulum about y: a bob of kMass at kLength below the hinge.
std::string PendulumUrdf() {
  return test::WriteTempFile(
      "armature_pendulum.urdf",
      "<robot name=\"pendulum\">\n  <link name=\"world\"/>\n"
      "  <joint name=\"hinge\" type=\"revolute\"><parent link=\"world\"/><child link=\"arm\"/>"
      "<axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"10\"/></joint>\n"
      "  <link name=\"arm\"><inertial><origin xyz=\"0 0 -0.8\"/><mass value=\"2\"/>"
      "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n"
      "</robot>\n");
}

/// Period from the upward zero crossings of q (linear interpolation between samples).
double MeasuredPeriod(const Recording& rec) {
  std::vector<double> crossings;
  for (size_t k = 1; k < rec.t.size(); ++k) {
    const double a = rec.q[k - 1], b = rec.q[k];
    if (a < 0 && b >= 0) crossings.push_back(rec.t[k - 1] + (rec.t[k] - rec.t[k - 1]) * (-a / (b - a)));
  }
  if (crossings.size() < 2) return 0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

Recording SwingPendulum(double armature) {
  const RobotDescription robot = LoadUrdf(PendulumUrdf());
  WorldSpec spec;
  spec.robot.posture["hinge"] = 0.02;  // Small angle: the period's amplitude term is 2.5e-5.
  spec.robot.gains["hinge"] = Gains{0, 0};
  if (armature > 0) spec.robot.armature["hinge"] = armature;
  spec.sim.duration_s = 8.0;
  spec.sim.accuracy = 1e-6;
  World world(robot, spec);
  return world.Run(nullptr);
}

TEST(Armature, PendulumPeriodIncludesTheReflectedInertia) {
  const double I = kMass * kLength * kLength + kIyy;
  for (const double A : {0.0, 0.3, 1.5}) {
    const Recording rec = SwingPendulum(A);
    ASSERT_TRUE(rec.complete) << rec.failure;
    const double expected = 2 * std::numbers::pi * std::sqrt((I + A) / (kMass * 9.81 * kLength));
    EXPECT_NEAR(MeasuredPeriod(rec), expected, 0.005 * expected) << "armature " << A;
  }
}

TEST(Armature, AddsToTheJointsOwnDiagonalOfTheMassMatrixOnly) {
  const RobotDescription robot = LoadUrdf(test::Hrp4likeUrdf());
  const WorldSpec bare_spec;
  RobotDescription bare_robot = robot;
  for (auto& b : bare_robot.bodies) b.joint.armature = 0;
  World bare(bare_robot, bare_spec);
  World geared(robot, bare_spec);
  const Eigen::MatrixXd M0 = bare.model().MassMatrix();
  const Eigen::MatrixXd M1 = geared.model().MassMatrix();
  const int off = bare.model().joint_velocity_offset();
  Eigen::MatrixXd expected = M0;
  const std::vector<std::string> names = robot.JointNames();
  int with_armature = 0;
  for (size_t j = 0; j < names.size(); ++j) {
    const double a = robot.bodies[static_cast<size_t>(robot.FindJoint(names[j]))].joint.armature;
    expected(off + static_cast<int>(j), off + static_cast<int>(j)) += a;
    with_armature += a > 0;
  }
  EXPECT_EQ(with_armature, static_cast<int>(names.size()));
  EXPECT_LT((M1 - expected).cwiseAbs().maxCoeff(), 1e-12 * M1.cwiseAbs().maxCoeff());
}

TEST(Armature, FreeFlightKeepsTheLinksMomentum) {
  // Zero gravity, no ground, a knee servo swinging the shank: the armature's torque acts between
  // parent and child, so the links' total momentum stays what it was (the rotor inertia is not
  // added to the bodies, which would change the whole body's angular momentum).
  const RobotDescription robot = LoadUrdf(test::Hrp4likeUrdf());
  WorldSpec spec;
  spec.sim.gravity = 0;
  spec.sim.duration_s = 0.5;
  spec.robot.ground_clearance.reset();
  spec.robot.base_position = Eigen::Vector3d(0, 0, 1);
  spec.robot.joint_velocity["R_KNEE_P"] = 2.0;
  spec.robot.joint_velocity["L_HIP_Y"] = -1.0;
  spec.sim.accuracy = 1e-7;
  World world(robot, spec);
  const Recording rec = world.Run(nullptr);
  ASSERT_TRUE(rec.complete) << rec.failure;
  const Eigen::Vector3d L0 = rec.angular_momentum.front(), p0 = rec.linear_momentum.front();
  ASSERT_GT(L0.norm(), 1e-2);  // The joint velocities do give the links momentum.
  ASSERT_GT(p0.norm(), 1e-2);
  for (size_t k = 0; k < rec.t.size(); ++k) {
    // Integration error at accuracy 1e-7 is ≈1e-5 relative, with or without armature.
    ASSERT_LT((rec.angular_momentum[k] - L0).norm(), 1e-4 * L0.norm()) << rec.t[k];
    ASSERT_LT((rec.linear_momentum[k] - p0).norm(), 1e-4 * p0.norm()) << rec.t[k];
  }
}

TEST(Armature, RobotsTakeTheirActuatorFiles) {
  const RobotDescription jvrc1 = LoadUrdf(test::Jvrc1Urdf());
  EXPECT_NE(jvrc1.rotor_inertia_file.find("jvrc1/rotor_inertia.txt"), std::string::npos);
  EXPECT_EQ(jvrc1.bodies[static_cast<size_t>(jvrc1.FindJoint("R_HIP_P"))].joint.armature, 0.1925);
  EXPECT_EQ(jvrc1.bodies[static_cast<size_t>(jvrc1.FindJoint("L_ANKLE_R"))].joint.armature, 0.0653);
  const RobotDescription hrp4 = LoadUrdf(test::Hrp4likeUrdf());
  EXPECT_GT(hrp4.bodies[static_cast<size_t>(hrp4.FindJoint("R_KNEE_P"))].joint.armature, 0.05);
  // A robot with joints and no file: armature 0 and a note (no note for a jointless ball).
  const RobotDescription ball = LoadUrdf(test::BallUrdf());
  EXPECT_TRUE(ball.warnings.empty());
  const std::filesystem::path bare_dir = std::filesystem::temp_directory_path() /
                                         ("ukemi_tests_" + std::to_string(getpid())) /
                                         "no_actuators";
  std::filesystem::create_directories(bare_dir);
  std::filesystem::copy_file(PendulumUrdf(), bare_dir / "robot.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  const RobotDescription bare = LoadUrdf((bare_dir / "robot.urdf").string());
  EXPECT_TRUE(bare.rotor_inertia_file.empty());
  bool noted = false;
  for (const Diagnostic& d : bare.warnings)
    noted = noted || (d.severity == Severity::kNote &&
                      d.message.find("no rotor_inertia.txt") != std::string::npos);
  EXPECT_TRUE(noted);
}

/// The pendulum's URDF in a folder of its own with `rotor_inertia` beside it; returns the URDF.
std::string PendulumWithActuatorFile(const std::string& folder, const std::string& rotor_inertia) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("ukemi_tests_" + std::to_string(getpid())) / folder;
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(PendulumUrdf(), dir / "robot.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / kRotorInertiaFile) << rotor_inertia;
  return (dir / "robot.urdf").string();
}

TEST(Armature, RotorInertiaAndGearRatioGiveNSquaredJ) {
  const RobotDescription robot =
      LoadUrdf(PendulumWithActuatorFile("armature_gear", "# J N\nhinge 2e-5 100\n"));
  EXPECT_NEAR(robot.bodies[static_cast<size_t>(robot.FindJoint("hinge"))].joint.armature, 0.2, 1e-12);
}

TEST(Armature, BadActuatorFileLinesAreDiagnosed) {
  const std::string urdf =
      PendulumWithActuatorFile("armature_bad", "hinge fast\nknee 0.1\nhinge -1\n");
  const std::string file =
      (std::filesystem::path(urdf).parent_path() / kRotorInertiaFile).string();
  try {
    LoadUrdf(urdf);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string text = e.Format();
    EXPECT_NE(text.find(file + ":1:1: error: expected 'JOINT ARMATURE' (kg*m^2) or "
                               "'JOINT ROTOR_INERTIA GEAR_RATIO', non-negative numbers"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find(file + ":2:1: error: unknown joint 'knee' for robot 'pendulum'"),
              std::string::npos)
        << text;
  }
}

/// Largest |q̇| over the joints before the first impact of a 1 m drop (servos holding the
/// posture: with armature nothing should move in free fall).
double FreeFallJointSpeed(const std::string& urdf, const std::string& posture) {
  const RobotDescription robot = LoadUrdf(urdf);
  WorldSpec spec;
  spec.surfaces.push_back(test::Ground());
  spec.robot.posture = LoadPosture(posture, robot);
  spec.robot.ground_clearance = 1.0;
  spec.sim.duration_s = 0.44;  // The soles land at 0.4515 s.
  World world(robot, spec);
  const Recording rec = world.Run(nullptr);
  EXPECT_TRUE(rec.complete) << rec.failure;
  double worst = 0;
  for (double v : rec.qd) worst = std::max(worst, std::abs(v));
  return worst;
}

TEST(Armature, NoServoChatterInFreeFall) {
  EXPECT_LT(FreeFallJointSpeed(test::Hrp4likeUrdf(),
                               test::SourceDir() + "/robots/hrp4like/half_sitting.txt"),
            0.01);
  EXPECT_LT(FreeFallJointSpeed(test::Jvrc1Urdf(),
                               test::SharedDir() + "/robots/jvrc1/half_sitting.txt"),
            0.01);
}

}  // namespace
}  // namespace ukemi
