#pragma once
// The tiny hand-built scene the render tests draw: a three-body "robot" (a box torso, a sphere
// head, a horizontal cylinder arm, all one red) over a grey ground beside a blue box, recorded
// at six samples 0.1 s apart that slide it 0.2 m along y each, seen by a fixed camera.
#include <Eigen/Core>
#include <vector>

#include "engine/render/video_spec.h"
#include "engine/robot/robot_description.h"
#include "engine/world/recording.h"
#include "engine/world/world_spec.h"

namespace ukemi::test {

/// Robot visual colour (every visual) and the surfaces' colours.
inline const Eigen::Vector4d kRobotRgba{0.9, 0.1, 0.1, 1.0};
inline const Eigen::Vector4d kGroundRgba{0.6, 0.6, 0.6, 1.0};
inline const Eigen::Vector4d kBoxRgba{0.2, 0.3, 0.8, 1.0};

/// Resolution of the stored masks.
constexpr int kMaskWidth = 160;
constexpr int kMaskHeight = 120;

struct TestScene {
  RobotDescription robot;
  std::vector<SurfaceSpec> surfaces;
  Recording rec;
  VideoSpec spec;  ///< 160 × 120, 10 fps, fixed camera, no overlay, no arrows.
};

/// Builds the scene. Sample k (t = 0.1 k s) has the robot at y = −0.5 + 0.2 k.
TestScene MakeTestScene();

/// A rotation about a world axis by `angle` [rad] (local helper: no engine library needed).
Eigen::Matrix3d AxisRotation(const Eigen::Vector3d& axis, double angle);

}  // namespace ukemi::test
