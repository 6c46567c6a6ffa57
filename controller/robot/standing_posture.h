#pragma once
// A standing posture drafted from a robot's tree and geometry alone (`ukemi robot init`,
// docs/robots.md "The standing posture"): soles level and coplanar at their start separation,
// the CoM over the middle of the soles, the knees bent so that each ankle is at a fixed fraction
// of the straight leg's reach below its hip, every joint within its limits with a margin. A
// damped Gauss-Newton on the leg joints; the root stays unrotated (as a scene places it) and
// every other joint keeps its start value.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "controller/robot/fall_robot_draft.h"
#include "engine/robot/robot_description.h"
#include "engine/world/world_spec.h"

namespace ukemi::fall {

/// The rule's constants, dimensionless (docs/robots.md "The standing posture").
struct StandingPostureOptions {
  /// The hip-to-ankle distance is (1 − crouch) × the straight leg's length (thigh + shank).
  double crouch = 0.05;
  /// Each joint stays this fraction of its range inside its limits.
  double limit_margin = 0.05;
  /// [m/s²], for the holding torques: the engine's default (SimulationSettings::gravity).
  double gravity = SimulationSettings{}.gravity;
};

/// A leg joint's static holding torque, each foot carrying its share of the weight.
struct HoldingTorque {
  std::string joint;
  double torque = 0;  ///< [N·m] (signed: what the servo must give).
  double effort = 0;  ///< The URDF's limit [N·m]; 0 when it has none.
};

struct StandingPosture {
  std::map<std::string, double> q;  ///< Every movable joint [rad or m].
  std::vector<HoldingTorque> holding;
  /// Each foot's sole centre (in the foot body's frame) and the sole normal (out of the sole,
  /// pointing down when standing), found from the foot's collision spheres.
  Eigen::Vector3d sole_center[2], sole_normal[2];
  std::vector<std::string> notes;
};

/// Solves the posture starting from `start` (joint → q; joints not listed at 0) with the roles
/// `roles` (the feet are its limbs left_foot / right_foot, the knees and hips its knee and
/// hip_pitch). Throws std::runtime_error with the reason when the legs cannot reach it (too few
/// joints, limits, no sole geometry). Deterministic.
StandingPosture SolveStandingPosture(const RobotDescription& robot,
                                     const std::map<std::string, double>& start,
                                     const FallRobotDraft& roles,
                                     const StandingPostureOptions& options = {});

}  // namespace ukemi::fall
