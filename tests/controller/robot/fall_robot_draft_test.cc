// The draft of fall_controller.txt (controller/robot/fall_robot_draft.h) found from the tree and
// the geometry alone, on hrp4like and JVRC-1, against the files written for them by hand.
#include "controller/robot/fall_robot_draft.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/robot/urdf_loader.h"

namespace ukemi::fall {
namespace {

/// A posture file: `JOINT value` lines, `#` comments.
std::map<std::string, double> ReadPosture(const std::string& path) {
  std::map<std::string, double> q;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string joint;
    double value = 0;
    if (words >> joint >> value) q[joint] = value;
  }
  return q;
}

const DraftLimb& Limb(const FallRobotDraft& d, const std::string& name) {
  for (const DraftLimb& l : d.limbs)
    if (l.name == name) return l;
  throw std::runtime_error("no limb " + name);
}

using Names = std::vector<std::string>;

TEST(FallRobotDraft, Hrp4likeAsWrittenByHand) {
  const RobotDescription robot = LoadUrdf(UKEMI_TEST_SOURCE_DIR "/robots/hrp4like/hrp4like.urdf");
  const FallRobotDraft d =
      DraftFallRobot(robot, ReadPosture(UKEMI_TEST_SOURCE_DIR "/robots/hrp4like/half_sitting.txt"));
  std::cout << FallRobotText(d, "hrp4like");
  EXPECT_EQ(d.torso, "torso");
  // The shoulder: the body of the arm's first joint (the hand-written file names L_upper_arm,
  // two joints further, at the same point: hrp4like's shoulder axes meet).
  EXPECT_EQ(robot.bodies[static_cast<size_t>(robot.FindBody(d.shoulder[0]))].joint.name,
            "L_SHOULDER_P");
  EXPECT_EQ(Limb(d, "left_hand").frame, "L_hand");
  EXPECT_EQ(Limb(d, "left_hand").chain, (Names{"L_hand", "L_forearm", d.shoulder[0]}));
  EXPECT_EQ(Limb(d, "right_hand").comply, (Names{"R_ELBOW_P", "R_SHOULDER_P"}));
  EXPECT_EQ(Limb(d, "left_knee").chain, (Names{"L_shank", "L_thigh"}));
  EXPECT_EQ(Limb(d, "left_knee").comply, (Names{"L_HIP_P"}));
  EXPECT_EQ(Limb(d, "right_foot").chain, (Names{"R_foot", "R_shank", "R_thigh"}));
  EXPECT_EQ(Limb(d, "right_foot").comply, (Names{"R_KNEE_P", "R_HIP_P"}));
  EXPECT_EQ(d.arm_joints[1], (Names{"R_SHOULDER_P", "R_SHOULDER_R", "R_SHOULDER_Y", "R_ELBOW_P"}));
  EXPECT_EQ(d.elbow[0], "L_ELBOW_P");
  EXPECT_EQ(d.knee[1], "R_KNEE_P");
  EXPECT_EQ(d.torso_forward, Eigen::Vector3d::UnitX());
  EXPECT_EQ(d.torso_up, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(d.knee_flexion[0], 1);    // fall_posture L_KNEE_P 0.5
  EXPECT_EQ(d.hip_flexion[0], -1);    // fall_posture L_HIP_P -0.25
  EXPECT_EQ(d.elbow_flexion[0], -1);  // HRP elbows flex toward q < 0, straight at 0.
  EXPECT_EQ(d.elbow_straight[0], 0.0);
}

TEST(FallRobotDraft, Jvrc1AsWrittenByHand) {
  const RobotDescription robot = LoadUrdf(UKEMI_TEST_SHARED_DIR "/robots/jvrc1/urdf/jvrc1.urdf");
  const FallRobotDraft d =
      DraftFallRobot(robot, ReadPosture(UKEMI_TEST_SHARED_DIR "/robots/jvrc1/half_sitting.txt"));
  std::cout << FallRobotText(d, "jvrc1");
  EXPECT_EQ(d.shoulder[0], "L_SHOULDER_P_S");
  // The hand: the wrist (its three joints meet there), not the thumb at the end of the branch.
  EXPECT_EQ(Limb(d, "left_hand").chain, (Names{"L_WRIST_Y_S", "L_ELBOW_P_S", "L_SHOULDER_P_S"}));
  EXPECT_EQ(Limb(d, "left_knee").chain, (Names{"L_KNEE_S", "L_HIP_P_S"}));
  EXPECT_EQ(Limb(d, "right_foot").chain, (Names{"R_ANKLE_P_S", "R_KNEE_S", "R_HIP_P_S"}));
  EXPECT_EQ(d.arm_joints[0], (Names{"L_SHOULDER_P", "L_SHOULDER_R", "L_SHOULDER_Y", "L_ELBOW_P"}));
  EXPECT_EQ(d.elbow[1], "R_ELBOW_P");
  EXPECT_EQ(d.knee[0], "L_KNEE");
}

}  // namespace
}  // namespace ukemi::fall

namespace ukemi::fall {
namespace {

// Talos as published (PAL Robotics, ../shared/robots/example-robot-data): no file was written
// for it by hand; the roles are checked against its published kinematics (legs 1–6, arms 1–7
// with the elbow at joint 4, grippers beyond the 7th).
TEST(FallRobotDraft, TalosAsPublished) {
  const RobotDescription robot =
      LoadUrdf(UKEMI_TEST_SHARED_DIR
               "/robots/example-robot-data/robots/talos_data/robots/talos_reduced.urdf");
  const FallRobotDraft d = DraftFallRobot(robot, {});
  std::cout << FallRobotText(d, "talos");
  EXPECT_EQ(d.knee[0], "leg_left_4_joint");
  EXPECT_EQ(d.knee[1], "leg_right_4_joint");
  EXPECT_EQ(d.elbow[0], "arm_left_4_joint");
  EXPECT_EQ(d.elbow[1], "arm_right_4_joint");
  EXPECT_EQ(Limb(d, "left_foot").frame, "leg_left_6_link");
}

}  // namespace
}  // namespace ukemi::fall
