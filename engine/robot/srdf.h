#pragma once
// What a robot's SRDF (the MoveIt / Pinocchio semantic description) publishes that ukemi uses:
// a group state as the initial posture, and <rotor_params> as joint armature (docs/robots.md).
// TinyXML positions give every error its file:line:col.
#include <map>
#include <string>
#include <vector>

#include "engine/robot/robot_description.h"

namespace ukemi {

/// One joint value of a group state, with where it is written.
struct SrdfJointValue {
  std::string joint;
  double value = 0;
  SourceLocation where;
  std::string source_line;
};

/// The joint values of group state `state` of the SRDF at `path`, for `robot`: one value per
/// movable joint. Joints the robot does not move are skipped when they are a free-flyer (7
/// values: the scenario places the base) or a locked mimic joint; any other unknown joint, or a
/// value that is not one number, is an error at its line. An unknown state is an InputError at
/// `state_where` (with `state_line`) listing the file's group states.
std::vector<SrdfJointValue> ReadSrdfGroupState(const std::string& path, const std::string& state,
                                               const RobotDescription& robot,
                                               const SourceLocation& state_where,
                                               const std::string& state_line);

/// The SRDF published beside `robot`'s URDF: a `*.srdf` in the URDF's folder, its parent, or
/// the parent's `srdf/`, whose <robot name> is the URDF's (the first by name); "" if none.
std::string FindRobotSrdf(const RobotDescription& robot);

/// Sets the armature of each joint of `robot` that has none yet from the SRDF's
/// <rotor_params>: reflected inertia = rotor inertia (`mass`, as Pinocchio reads it) × gear
/// ratio², the joint's armature_source naming the file. Returns how many joints it set. No
/// <rotor_params>: 0. Errors (an unknown joint, a missing or negative number) at their line.
int ApplySrdfRotorParams(const std::string& path, RobotDescription& robot);

}  // namespace ukemi
