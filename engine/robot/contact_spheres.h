#pragma once
// Collision geometry → contact spheres, the only robot-side contact shape (docs/engine.md):
// a sphere is itself; a box or a cylinder gets 8 corner spheres; a mesh gets spheres at the
// corners of the patches where it touches its bounding box (the support-patch rule).
#include <string>
#include <vector>

#include "engine/common/diagnostic.h"
#include "engine/robot/robot_description.h"

namespace ukemi {

/// The contact spheres of collision element `name` with shape `s`, posed X_BG in its body.
/// Meshes are read through LoadMesh (InputError at `where` if unreadable).
std::vector<CollisionSphere> ContactSpheresFor(const std::string& name, const Shape& s,
                                               const Pose& X_BG, const SourceLocation& where);

}  // namespace ukemi
