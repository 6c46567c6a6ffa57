#pragma once
// Servo gains derived from the robot (`ukemi robot init`, docs/robots.md "Servo gains from the
// robot"), for any humanoid: each joint's stiffness K from the load it holds in the standing
// posture and its effort limit, each leg's pitch joints stiff enough that gravity barely
// softens the standing robot, its damping B critical on its own inertia with armature, K
// bounded by what a PD sampled at the control period keeps stable on the inertia it moves.
#include <map>
#include <string>
#include <vector>

#include "controller/gains/servo_bounds.h"
#include "controller/robot/standing_posture.h"
#include "engine/robot/robot_description.h"

namespace ukemi::fall {

/// The rule's constants (docs/robots.md gives the reasons).
struct ServoGainOptions {
  /// The standing sag each joint's K keeps its holding torque within [rad or m].
  double sag = 0.01;
  /// The tracking floor: the joint's full effort at this error [rad or m] (the engine's default
  /// K = effort / 0.05 = 20 × effort).
  double full_effort_error = 0.05;
  /// The control period T the gains are sampled at [s] (the controller's default).
  double period = 0.005;
  /// K ≤ stability × I / T²: with B critical, a PD sampled every T on the inertia I is stable
  /// for K < I / T² (gains::StablePdBounds); 0.5 leaves half of it as margin.
  double stability = gains::kPdStabilityShare;
  /// Each leg's pitch joints in series (1/S = Σ 1/K) give at least sway × m·g·h / 2, m·g·h
  /// being the toppling stiffness of the robot's weight at its CoM height h above the soles:
  /// gravity then softens the standing robot by 1/sway, and a sway's deflection stays near its
  /// static value.
  double sway = 10;
  /// [m/s²] for the holding torques of the joints off the legs.
  double gravity = SimulationSettings{}.gravity;
};

struct DraftGain {
  std::string joint;
  double K = 0, B = 0;
  double holding = 0;  ///< |τ| (or |f|) the joint holds standing [N·m or N].
  /// Its diagonal of the mass matrix at the posture, armature included: what B is critical on.
  double inertia = 0;
  /// The inertia K is bounded on: `inertia`, or for a joint between the root and a foot the
  /// larger inertia of the rest of the robot about its axis (standing, it moves the body).
  double bound_inertia = 0;
  double armature = 0;  ///< The part of `inertia` that is armature.
  /// What set K: "load" (the sag), "effort" (the tracking floor), "sway" (the leg's series
  /// stiffness) or "stability" (the bound, lower than the others: the joint sags more).
  std::string rule;
};

struct ServoGainDraft {
  std::vector<DraftGain> gains;  ///< One per movable joint, in the robot's order.
  std::vector<std::string> notes;
};

/// The gains at `posture` (joint → q; joints not listed at 0), the feet being the left_foot and
/// right_foot limbs of `roles`. The leg joints hold what
/// `standing.holding` says (each sole carrying its share of the weight); every other joint holds
/// the weight of the bodies beyond it. Deterministic.
ServoGainDraft DraftServoGains(const RobotDescription& robot,
                               const std::map<std::string, double>& posture,
                               const FallRobotDraft& roles, const StandingPosture& standing,
                               const ServoGainOptions& options = {});

}  // namespace ukemi::fall
