#pragma once
// Everything robot-specific the fall controller needs, read from the robot-side file
// `fall_controller.txt` (docs/robots.md): the torso frame and axes, the shoulders, the landing
// limbs (hands, knees, feet) with their impact points and kinematic chains (for Def. 1), the
// arm joints (for the workspace polyhedra), the pre-impact posture offsets and the capsules for
// self-collision avoidance. No value in controller/ names a link of a particular robot.
#include <Eigen/Core>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "controller/wbc/whole_body_qp.h"
#include "engine/common/diagnostic.h"

namespace ukemi {
class RobotModel;
}

namespace ukemi::fall {

/// A landing limb: a point of a frame that should take the impact.
struct Limb {
  std::string name;   ///< left_hand, right_hand, left_knee, right_knee, left_foot, right_foot.
  std::string frame;  ///< The impacting body's frame.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< Impact point in that frame.
  /// Frames whose origins are the joints from the impacting body toward the root (Def. 1).
  std::vector<std::string> chain;
  /// The motors that comply when this limb lands (Eq. 2.1's S_M): for a hand the elbow and
  /// shoulder, for a knee the hip, for a foot the knee and hip.
  std::vector<std::string> comply;
};

struct FallRobot {
  std::string file;  ///< Where it was read from.
  std::string torso;
  Eigen::Vector3d torso_forward = Eigen::Vector3d::UnitX();  ///< In the torso frame.
  Eigen::Vector3d torso_up = Eigen::Vector3d::UnitZ();
  std::string shoulder[2];  ///< Frames of the left [0] and right [1] shoulders.
  std::map<std::string, Limb> limbs;
  std::vector<std::string> arm_joints[2];  ///< Left, right: shoulder to wrist.
  /// Pre-impact posture: joint → angle added to the posture at detection (knees bent, elbows
  /// away from their singularity, wrists pulled up) [rad].
  std::map<std::string, double> fall_posture;
  /// The elbow joints whose flexion the reshaping sets (Yoshikawa, §2.3); empty: left to
  /// `fall_posture`.
  std::string elbow[2];
  /// The elbows' flexion when the hands land on the ground in a front fall, in place of
  /// Yoshikawa's π/2 (`elbow SIDE JOINT ground_flexion F`): an elbow too weak to hold the upper
  /// body at π/2 lands straighter [rad].
  double ground_elbow_flexion[2] = {M_PI / 2, M_PI / 2};
  /// The sign of q that flexes each elbow (`flexes +` / `flexes -`); 0: toward the limit farther
  /// from `elbow_straight` (the rule for elbows straight at q = 0 with a one-sided range).
  int elbow_flexes[2] = {0, 0};
  /// The elbow's q where the arm is straight (`straight Q`) [rad]: 0 for most robots, π/2 for
  /// one whose elbow is bent at q = 0 and straight at q = π/2.
  double elbow_straight[2] = {0, 0};
  /// The buttock's point nearest the ground in a back fall (Fig. 2.6's P_b); empty frame: the
  /// back fall uses the front fall's fixed shoulder angle.
  std::string buttock_frame;
  Eigen::Vector3d buttock_point = Eigen::Vector3d::Zero();
  std::map<std::string, wbc::Capsule> capsules;
  std::vector<std::pair<std::string, std::string>> avoid;  ///< Capsule pairs.

  const Limb& limb(const std::string& name) const { return limbs.at(name); }
  std::vector<wbc::CollisionPair> CollisionPairs() const;
};

inline constexpr const char* kFallRobotFile = "fall_controller.txt";

/// Reads and checks `path` against the model (frames and joints exist). Throws InputError
/// (file:line:col, the line, a caret) for a bad file.
FallRobot ReadFallRobot(const std::string& path, const RobotModel& model);

/// The index of `joint` among the model's joints (the robot file's joints exist: ReadFallRobot
/// checked them); −1 if the model has no such joint.
int JointIndex(const RobotModel& model, const std::string& joint);

/// The robot-side file for a URDF: beside it, one folder up, then
/// <dir>/<urdf stem>/fall_controller.txt for each of `robot_dirs`; "" if none.
std::string FindFallRobotFile(const std::string& urdf_path,
                              const std::vector<std::string>& robot_dirs);

/// The robot-side file of a scene's robot: the one its `fall controller "FILE"` clause names
/// (`explicit_file`, resolved), else FindFallRobotFile(urdf_path, robot_dirs).
inline std::string FallRobotFileFor(const std::string& explicit_file, const std::string& urdf_path,
                                    const std::vector<std::string>& robot_dirs) {
  return !explicit_file.empty() ? explicit_file : FindFallRobotFile(urdf_path, robot_dirs);
}

}  // namespace ukemi::fall
