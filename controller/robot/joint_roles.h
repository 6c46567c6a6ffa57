#pragma once
// The joints a run's outputs show, chosen by their role in the robot's fall-controller file
// (docs/robots.md), never by their names: the plots of `run --plots`, the knee of `compare`'s
// knee plot and "knee stop hit" row, the leg of its `adaptive` K/B/tau plots (docs/outputs.md).
// Plain data: the roles of a robot without the file are empty (JointRoles::known() false), and
// the outputs fall back to the joints with the largest excursion.
#include <string>
#include <vector>

#include "engine/robot/robot_description.h"

namespace ukemi {

struct JointRoles {
  std::string file;  ///< The fall_controller.txt they were read from; "": the robot has none.
  /// Every joint the file gives a role: the joints of each landing limb's chain (the movable
  /// joints from the impacting body up to the chain's last frame, that frame's own joint
  /// included), the limbs' comply joints, the elbows and the arm joints; in the robot's joint
  /// order.
  std::vector<std::string> plotted;
  /// The knees: the joint of the body each `limb left_knee` / `limb right_knee` lands on (the
  /// shank's joint); "" when that body's joint is not movable.
  std::string knee[2];
  /// The right leg: the joints of `limb right_foot`'s chain, root first (hip to ankle).
  std::vector<std::string> leg;

  bool known() const { return !file.empty(); }
};

namespace fall {
struct FallRobot;
}

/// The roles of `robot`'s joints in its fall-controller file (read and checked already).
JointRoles JointRolesOf(const fall::FallRobot& file, const RobotDescription& robot);

}  // namespace ukemi
