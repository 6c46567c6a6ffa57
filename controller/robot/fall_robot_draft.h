#pragma once
// A draft of a robot's fall_controller.txt (docs/robots.md), found from its kinematic tree and
// its collision geometry alone, for any humanoid: no link or joint name is looked at. The rules
// (docs/robots.md "Drafting the robot file"):
// - the feet are the bodies nearest the root whose geometry reaches the lowest point of the
//   robot, one each side; the pelvis is their common ancestor;
// - the hands are the ends of the two side branches of the upper body (the common ancestor of
//   each side's leaves: a wrist with fingers, or the hand itself); the torso is their common
//   ancestor, a shoulder the first body from the torso toward a hand;
// - the knee is the leg's pitch joint (axis along the robot's lateral axis) nearest the middle
//   of hip and ankle; the elbow the arm's joint whose axis is across the arm nearest the middle
//   of its length;
// - directions come from the geometry, not from the signs of limits: the knee flexes the way
//   that moves the ankle back, the hip the way that moves the knee forward; the elbow is
//   straight where the wrist is farthest from the shoulder, and flexes from there the way that
//   moves the hand forward.
#include <Eigen/Core>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/robot/robot_description.h"

namespace ukemi::fall {

/// One landing limb as fall_controller.txt's `limb` line has it.
struct DraftLimb {
  std::string name;                                 ///< left_hand, ..., right_foot.
  std::string frame;                                ///< The impacting body.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< Impact point in that body's frame.
  std::vector<std::string> chain;   ///< Bodies from the impacting one toward the root.
  std::vector<std::string> comply;  ///< Joints that comply when it lands.
};

/// A self-collision capsule as fall_controller.txt's `capsule` line has it.
struct DraftCapsule {
  std::string name, frame;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  ///< In frame.
  double radius = 0;
};

struct FallRobotDraft {
  std::string torso, pelvis;
  Eigen::Vector3d torso_forward = Eigen::Vector3d::UnitX(), torso_up = Eigen::Vector3d::UnitZ();
  std::string shoulder[2];  ///< Left, right.
  std::vector<DraftLimb> limbs;
  std::vector<std::string> arm_joints[2];  ///< Shoulder to elbow.
  std::string elbow[2];
  /// +1 or −1: the sign of q that flexes each elbow, from the geometry.
  int elbow_flexion[2] = {1, 1};
  /// Each elbow's q where the arm is straight (farthest wrist from the shoulder) [rad].
  double elbow_straight[2] = {0, 0};
  std::string knee[2], hip_pitch[2];
  int knee_flexion[2] = {1, 1};   ///< The sign of q that moves the ankle back.
  int hip_flexion[2] = {-1, -1};  ///< The sign of q that moves the knee forward.
  std::string buttock;
  Eigen::Vector3d buttock_point = Eigen::Vector3d::Zero();
  /// Self-collision capsules and the pairs kept apart (DraftCapsules); empty until then.
  std::vector<DraftCapsule> capsules;
  std::vector<std::pair<std::string, std::string>> avoid;
  /// Each guess and what could not be decided, for the user to read (`ukemi robot init`).
  std::vector<std::string> notes;
};

/// Drafts the file for `robot` in `posture` (joint → q; joints not listed at 0). Throws
/// std::runtime_error with the reason when the tree is not a humanoid's as the rules above see
/// it (no two feet, no two arms, a hand or a knee without collision geometry).
FallRobotDraft DraftFallRobot(const RobotDescription& robot,
                              const std::map<std::string, double>& posture);

/// Adds to `draft` the capsules of the torso, the head, the thighs, the forearms and the hands,
/// each fitted to its body's collision spheres (docs/robots.md "Drafting the robot file"), and
/// the pairs to keep apart: each hand and forearm from the torso and from its own side's thigh,
/// each hand from the head; a pair closer than 2 cm at `posture` (the standing one) is left
/// out with a note. A body without collision geometry gets no capsule (a note says so).
void DraftCapsules(const RobotDescription& robot, const std::map<std::string, double>& posture,
                   FallRobotDraft& draft);

/// The draft as fall_controller.txt text: a header naming the robot and the rules, the notes as
/// comments, then one key per line.
std::string FallRobotText(const FallRobotDraft& draft, const std::string& robot_name);

}  // namespace ukemi::fall
