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

struct UrdfOptions {
  /// `repair inertia`: a moving body whose inertia is impossible gets the nearest valid one
  /// (RepairInertia) instead of being an error; each change is in inertia_repairs.
  bool repair_inertia = false;
};

/// Loads and checks a URDF file. Throws InputError (file:line:col, source line, caret, what was
/// expected) for a missing file, malformed XML, an unknown joint type, a negative mass, a moving
/// body (fixed joints merged) without mass or with an impossible inertia, a missing mesh or
/// package, a mesh assimp cannot read, and so on.
RobotDescription LoadUrdf(const std::string& path, const UrdfOptions& options = {});

/// Why the inertia `I` (about the COM) of a body of mass `m` is impossible ("" when it is
/// valid): "the tensor is zero", "it is not positive definite", "the triangle inequality fails".
std::string InertiaProblem(const Eigen::Matrix3d& I);

/// The nearest valid inertia to `I` (docs/robots.md, `repair inertia`): in I's principal axes,
/// each moment is raised to at least floor = 1e-3 * mass * size^2, then, if the largest moment c
/// exceeds the sum of the other two a + b, the moments are projected onto a + b = c (a and b
/// raised, c lowered, each by (c - a - b) / 3: the nearest tensor in the Frobenius norm).
Eigen::Matrix3d RepairInertia(const Eigen::Matrix3d& I, double mass, double size);

/// Reads a posture file (`JOINT value` per line in radians or metres, `#` comments).
/// Unknown joints are InputErrors pointing at their line.
std::map<std::string, double> LoadPosture(const std::string& path, const RobotDescription& robot);

}  // namespace ukemi
