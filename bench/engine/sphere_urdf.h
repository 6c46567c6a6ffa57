#pragma once
// ukemi's model of a robot written back as URDF, for MuJoCo: the bodies as ukemi merged them
// (fixed joints and locked mimic joints folded in), their inertias, the movable joints with
// their limits, and ukemi's contact spheres as the only collision geometry. MuJoCo then
// simulates the same model as ukemi even for robots whose own collision meshes it cannot read
// (JVRC-1's DAE files).
#include <string>

#include "engine/robot/robot_description.h"

namespace ukemi::bench {

/// The URDF text; the root body's joint (free in ukemi) is left out.
std::string SphereModelUrdf(const RobotDescription& robot);

}  // namespace ukemi::bench
