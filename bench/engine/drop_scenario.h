#pragma once
// The benchmarked scenario, shared by the ukemi and MuJoCo runs: a robot in half-sitting,
// lowest collision sphere 1 m above a flat ground, default stiff servos holding the posture,
// no controller, 3 s of simulated time. Two robots: hrp4like (ours) and JVRC-1 (a model written
// by others, DAE meshes, the robot users bring).
#include <map>
#include <string>

#include "engine/robot/robot_description.h"
#include "engine/world/world_spec.h"

namespace ukemi::bench {

constexpr double kDropHeight = 1.0;  ///< Lowest sphere above the ground at t = 0 [m].
constexpr double kDuration = 3.0;    ///< Simulated time per run [s].
/// Drop oracle: free fall over kDropHeight, √(2h/g) [s].
constexpr double kExpectedImpact = 0.4515;
/// How far a run's first impact may be from kExpectedImpact before it is flagged [s].
constexpr double kImpactTolerance = 0.003;

/// A benchmarked robot: its description (with its rotor_inertia.txt) and half-sitting posture.
struct BenchRobot {
  std::string key;  ///< "hrp4like", "jvrc1": the benchmark names' prefix.
  RobotDescription robot;
  std::map<std::string, double> posture;
};

/// Loaded once per process.
const BenchRobot& Hrp4like();
const BenchRobot& Jvrc1();

/// The drop world with the given simulation settings (duration forced to kDuration).
WorldSpec DropSpec(const BenchRobot& robot, const SimulationSettings& sim);

}  // namespace ukemi::bench
