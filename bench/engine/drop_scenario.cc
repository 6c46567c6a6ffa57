#include "bench/engine/drop_scenario.h"

#include "engine/robot/urdf_loader.h"

namespace ukemi::bench {
namespace {

BenchRobot Load(const std::string& key, const std::string& urdf, const std::string& posture) {
  BenchRobot r;
  r.key = key;
  r.robot = LoadUrdf(urdf);
  r.posture = LoadPosture(posture, r.robot);
  return r;
}

}  // namespace

const BenchRobot& Hrp4like() {
  static const BenchRobot r = Load("hrp4like", UKEMI_BENCH_SOURCE_DIR "/robots/hrp4like/hrp4like.urdf",
                                   UKEMI_BENCH_SOURCE_DIR "/robots/hrp4like/half_sitting.txt");
  return r;
}

const BenchRobot& Jvrc1() {
  static const BenchRobot r = Load("jvrc1", UKEMI_BENCH_SHARED_DIR "/robots/jvrc1/urdf/jvrc1.urdf",
                                   UKEMI_BENCH_SHARED_DIR "/robots/jvrc1/half_sitting.txt");
  return r;
}

WorldSpec DropSpec(const BenchRobot& robot, const SimulationSettings& sim) {
  WorldSpec spec;
  spec.name = robot.key + "_drop_1m";
  spec.robot.urdf_path = robot.robot.urdf_path;
  spec.robot.posture = robot.posture;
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
