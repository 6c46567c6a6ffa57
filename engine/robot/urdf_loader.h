#pragma once
// URDF → RobotDescription with urdfdom (model) and TinyXML (positions for diagnostics).
// Rules (docs/robots.md): links joined by fixed joints are merged into their parent and kept as
// named frames; mimic joints are locked at their value with the master at zero; a root link
// named "world" makes the robot fixed-base; `package://NAME/...` resolves to the folder holding
// NAME's package.xml (searched upward from the URDF) or to a folder named NAME beside it;
// collision boxes, cylinders and meshes become contact spheres at their corners.
#include <map>
#include <string>

#include "engine/robot/robot_description.h"

namespace ukemi {

/// Loads and checks a URDF file. Throws InputError (file:line:col, source line, caret, what was
/// expected) for a missing file, malformed XML, an unknown joint type, a non-positive mass, an
/// invalid inertia, a missing mesh, a mesh assimp cannot read, and so on.
RobotDescription LoadUrdf(const std::string& path);

/// Reads a posture file (`JOINT value` per line in radians or metres, `#` comments).
/// Unknown joints are InputErrors pointing at their line.
std::map<std::string, double> LoadPosture(const std::string& path, const RobotDescription& robot);

}  // namespace ukemi
