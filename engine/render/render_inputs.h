#pragma once
// What a video shows: a robot, its environment and one recorded run of it.
#include <string>
#include <vector>

#include "engine/robot/robot_description.h"
#include "engine/world/recording.h"
#include "engine/world/world_spec.h"

namespace ukemi {

/// One run to render. The references must outlive the render call.
struct RenderInputs {
  const RobotDescription& robot;
  const std::vector<SurfaceSpec>& surfaces;
  const Recording& rec;    ///< Needs t, body_names, body_poses (base, phase optional).
  std::string strategy;    ///< Gain strategy shown in the overlay; empty hides the line.
  std::string title = {};  ///< Optional first overlay line (e.g. the scenario name).
};

}  // namespace ukemi
