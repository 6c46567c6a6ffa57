#pragma once
// The warnings of `ukemi check` (docs/cli.md "Warnings"): what makes a scenario's start a
// matter of luck on a robot the repository has never seen. Computed on the World built for the
// check, at the initial state, from values the robot itself gives (its mass, inertias, limits,
// fall-controller file); nothing here names or is tuned on a particular robot.
#include <optional>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "engine/common/diagnostic.h"
#include "engine/robot/robot_description.h"

namespace ukemi {

class World;
namespace fall {
struct FallRobot;
}

/// How close the CoM may come to the support polygon's edge [m] before `check` warns.
inline constexpr double kComEdgeMargin = 0.02;
/// A collision sphere touches a surface when it is within this of it [m].
inline constexpr double kTouchTolerance = 1e-3;
/// A link is light when the mass its joint moves (its body and every body beyond) is below
/// this fraction of the robot's mass.
inline constexpr double kLightLinkMassFraction = 0.01;

/// The support polygon and the CoM of a robot standing at its initial state.
struct StandingSupport {
  std::vector<Eigen::Vector2d> polygon;  ///< Convex hull of the touching points, CCW (x, y).
  Eigen::Vector2d com = Eigen::Vector2d::Zero();
  /// Signed distance from the CoM's ground projection to the polygon's boundary [m]: > 0
  /// inside, < 0 outside (a polygon of fewer than 3 points: minus the distance to it).
  double margin = 0;
};

/// The support of a free-based robot touching the ground (or any surface) at its initial state;
/// nullopt for a fixed base or a robot that touches nothing (a drop).
std::optional<StandingSupport> SupportAtStart(const World& world, const WorldSpec& spec);

/// The joint torques that hold the initial posture against gravity [N·m or N], movable joints
/// in RobotModel order: for a fixed base the generalized gravity force; for a free base the
/// weight carried by the touching points (least-squares contact forces balancing the base);
/// nullopt for a free base that touches nothing.
std::optional<std::vector<double>> HoldingTorques(const World& world, const WorldSpec& spec);

/// The discrete-time stability of a PD servo sampled every `period_s` with a zero-order hold on
/// a joint of inertia `inertia`: stable iff B·T < 2·I and K·T < 2·B (docs/cli.md).
bool SampledPdStable(double K, double B, double inertia, double period_s);

/// Every warning of the scenario's start (docs/cli.md lists them), each naming what to change,
/// at the scenario's posture (else robot) line or the fall-controller file's limb line.
std::vector<Diagnostic> StartWarnings(const Scenario& scenario, const World& world,
                                      const fall::FallRobot* fall_robot);

}  // namespace ukemi
