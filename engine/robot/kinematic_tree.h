#pragma once
// The forward kinematics of a RobotDescription at a posture, without Simbody: each body's pose
// in the world (the root at the origin, unrotated), each joint's origin and axis, and the
// tree's shape (children, depths, paths, common ancestors), with the bodies' collision spheres
// in the world. For what reads a robot's shape before any World exists: the fall-controller
// file's draft and the standing posture of `ukemi robot init`.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "engine/robot/robot_description.h"

namespace ukemi {

class KinematicTree {
 public:
  /// The bodies at `posture` (joint → q [rad or m]; joints not listed at 0).
  KinematicTree(const RobotDescription& robot, const std::map<std::string, double>& posture);

  size_t size() const { return X_WB_.size(); }
  const BodyDescription& body(int b) const { return robot_.bodies[static_cast<size_t>(b)]; }
  const Pose& X_WB(int b) const { return X_WB_[static_cast<size_t>(b)]; }
  const std::vector<int>& children(int b) const { return children_[static_cast<size_t>(b)]; }
  /// Revolute, continuous or prismatic.
  bool Movable(int b) const;
  /// Revolute or continuous.
  bool Revolute(int b) const;
  /// The body's inbound joint axis in the world.
  Eigen::Vector3d Axis(int b) const;
  /// The joint's origin (the body's frame origin) in the world.
  Eigen::Vector3d Origin(int b) const { return X_WB(b).p; }
  /// The number of joints between the body and the root.
  int Depth(int b) const;
  /// Whether `a` is `b` or one of `b`'s ancestors.
  bool IsAncestor(int a, int b) const;
  int CommonAncestor(int a, int b) const;
  /// The bodies from `from` (excluded) down to `to` (included), root side first.
  std::vector<int> Path(int from, int to) const;
  /// The lowest point of the body's collision spheres in the world; +inf without any.
  double Lowest(int b) const;
  /// The point of the collision spheres of `b` (and, with `subtree`, of its descendants)
  /// farthest along the world direction `u`, in b's frame; false when there is none.
  bool Extreme(int b, const Eigen::Vector3d& u, Eigen::Vector3d& p_B, bool subtree = true) const;
  /// The inertia [kg·m², or kg for a prismatic joint] about (along) the inbound joint axis of
  /// body `b` of the bodies beyond the joint (`beyond`: b and its descendants, the rest held
  /// still: the joint's diagonal of the mass matrix, armature excluded), or of all the others
  /// (the joint turning the rest of the robot about a limb held fixed, as a standing leg's joint
  /// does with its foot on the ground).
  double AxisInertia(int b, bool beyond) const;
  /// The whole robot's centre of mass in the world.
  Eigen::Vector3d CenterOfMass() const;

 private:
  const RobotDescription& robot_;
  std::vector<Pose> X_WB_;
  std::vector<std::vector<int>> children_;
};

}  // namespace ukemi
