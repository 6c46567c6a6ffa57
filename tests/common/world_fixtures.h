#pragma once
// Small worlds for engine tests: a ball, specs with a ground, hooks that record the model.
#include <string>

#include "engine/world/world_spec.h"
#include "tests/common/test_paths.h"

namespace ukemi::test {

/// A free 1 kg ball of radius `r` with one collision sphere ("ball" link).
inline std::string BallUrdf(double r = 0.05) {
  const std::string rs = std::to_string(r);
  return test::WriteTempFile("ball_" + rs + ".urdf",
      "<robot name=\"ball\">\n  <link name=\"ball\">\n"
      "    <inertial><mass value=\"1\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial>\n"
      "    <collision><geometry><sphere radius=\"" + rs + "\"/></geometry></collision>\n"
      "  </link>\n</robot>\n");
}

inline SurfaceSpec Ground(double friction = 0.8) {
  SurfaceSpec g;
  g.name = "ground";
  g.kind = SurfaceKind::kGround;
  g.material.static_friction = friction;
  g.material.dynamic_friction = friction * 0.9;
  return g;
}

}  // namespace ukemi::test
