#pragma once
// The benchmarked scenario, shared by the ukemi and MuJoCo runs: hrp4like in half-sitting,
// lowest collision sphere 1 m above a flat ground, default stiff servos holding the posture,
// no controller, 3 s of simulated time.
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

/// Paths in the source tree (baked in at configure time).
std::string Hrp4likeUrdfPath();
std::string HalfSittingPath();

/// hrp4like, loaded once per process.
const RobotDescription& Hrp4like();
/// Half-sitting posture, joint → q [rad], loaded once per process.
const std::map<std::string, double>& HalfSitting();

/// The drop world with the given simulation settings (duration forced to kDuration).
WorldSpec DropSpec(const SimulationSettings& sim);

}  // namespace ukemi::bench
