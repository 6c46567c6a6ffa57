#pragma once
// Joint armature from an MJCF (MuJoCo XML) file of the same robot (docs/robots.md): each
// <joint>'s armature attribute, else its class's (the element's `class`, else the nearest
// enclosing body's `childclass`, else the top-level default "main"), a nested <default> class
// inheriting what it does not set from its parent.
#include <string>

#include "engine/robot/robot_description.h"

namespace ukemi {

/// Sets the armature of every joint of `robot` that the MJCF at `path` names, over any earlier
/// source (armature_source becomes the file). Free joints are skipped; a hinge or slide joint
/// the robot does not move is an error at its line, as are malformed XML, a negative or
/// unreadable armature, an unknown class and an <include>. Returns how many joints it set.
int ApplyMjcfArmature(const std::string& path, RobotDescription& robot);

}  // namespace ukemi
