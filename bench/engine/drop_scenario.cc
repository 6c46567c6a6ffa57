#include "bench/engine/drop_scenario.h"

#include "engine/robot/urdf_loader.h"

namespace ukemi::bench {

std::string Hrp4likeUrdfPath() { return UKEMI_BENCH_SOURCE_DIR "/robots/hrp4like/hrp4like.urdf"; }
std::string HalfSittingPath() { return UKEMI_BENCH_SOURCE_DIR "/robots/hrp4like/half_sitting.txt"; }

const RobotDescription& Hrp4like() {
  static const RobotDescription robot = LoadUrdf(Hrp4likeUrdfPath());
  return robot;
}

const std::map<std::string, double>& HalfSitting() {
  static const std::map<std::string, double> posture = LoadPosture(HalfSittingPath(), Hrp4like());
  return posture;
}

WorldSpec DropSpec(const SimulationSettings& sim) {
  WorldSpec spec;
  spec.name = "hrp4like_drop_1m";
  spec.robot.urdf_path = Hrp4likeUrdfPath();
  spec.robot.posture = HalfSitting();
  spec.robot.ground_clearance = kDropHeight;
  SurfaceSpec ground;
  ground.name = "ground";
  ground.kind = SurfaceKind::kGround;
  spec.surfaces.push_back(ground);
  spec.sim = sim;
  spec.sim.duration_s = kDuration;
  return spec;
}

}  // namespace ukemi::bench
