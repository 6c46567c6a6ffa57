#pragma once
// A scenario after parsing and checking: the world to build, the controller to run and the
// expectations to check, each with its source location. Produced by ParseScenarioFile()
// (dsl/), consumed by the runner (cli/), the expectations (expect/) and reports.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dsl/variation.h"
#include "engine/common/diagnostic.h"
#include "engine/render/video_spec.h"
#include "engine/world/world_spec.h"

namespace ukemi {

/// The fall controller to run and its parameters (DESIGN.md §4 "controller").
struct ControllerSpec {
  std::string strategy = "none";  ///< One of KnownStrategies().
  double period_s = 0.005;
  /// "tilt" | "com" (CoM projection leaves the support) | "capture" (capture point leaves it) |
  /// "freefall" (IMU specific force below the threshold).
  std::string detect_rule = "tilt";
  /// [rad] for tilt (15 deg), [m] for com and capture, [m/s²] for freefall.
  double detect_threshold = 0.2617993877991494;
  std::string qp_backend = "goldfarb_idnani";  ///< A name of qp::QpBackends().
  bool landing_search = true;
  std::map<std::string, double> task_weights;    ///< Task name → weight.
  std::map<std::string, double> task_stiffness;  ///< Task name → k_p [1/s²].
  /// Where a `weight` or `stiffness` clause is written (TASK and its value) and that line: the
  /// run's diagnostic for a task the strategy does not have points there.
  struct TaskClause {
    SourceLocation where;
    std::string source_line;
  };
  std::map<std::string, TaskClause> weight_clauses, stiffness_clauses;  ///< By task name.
  int mpc_horizon = 15;
  double mpc_step_s = 0.015;
  int mpc_replan_ticks = 1;  ///< The preview is planned again every that many control ticks.
  int mpc_threads = 4;       ///< Threads of the per-contact preview work (1: serial).
  /// `limits horizon 50 ms`: the adaptive QP bounds the joints it tunes so that their limits hold
  /// over this horizon [s]; 0: no limit rows (the thesis's choice, §3.3.2).
  double limit_horizon_s = 0;
  /// `gain rate W`: the adaptive QP penalizes W (‖K − K_prev‖² + ‖B − B_prev‖²); 0: not (the
  /// thesis's Eq. 3.25).
  double gain_rate_weight = 0;
  /// `limits stiff on`: the adaptive QP keeps a joint that could no longer stop short of a limit
  /// at least as stiff as at detection (gains::AdaptiveQpSettings::limit_stiffness); off: not.
  bool limit_stiff = false;
  /// `limits brake on`: the whole-body QPs also bound each joint's speed toward its limits by
  /// what its torque can stop (wbc::WbcSettings::braking); off: the damped band alone.
  bool limit_brake = false;
  /// `contacts relax on`: a whole-body or adaptive QP its no-sliding rows (Eq. 3.22) make
  /// infeasible is solved again with them as a cost (fall::kNoSlipRelaxWeight); off: the previous
  /// command is kept.
  bool contacts_relax = false;
  /// `gains monotone on`: after a limb's impact the adaptive QP never lowers its joints' K
  /// (gains::AdaptiveQpSettings::monotone_stiffness); off: Eq. 3.24's bounds alone.
  bool gains_monotone = false;
  /// `gains servo on`: the adaptive QP bounds each joint's K and B by what a PD sampled at the
  /// control period keeps stable on its inertia with armature (gains::StablePdBounds); off: the
  /// constant bounds of Eq. 3.24.
  bool gains_servo = false;
  bool impact_anticipation = true;
  /// `pull up 0.2 m`: a hand landing on a raised surface (a box's or a table's top) is pulled up
  /// (§2.3): its arm aims that high above the BIP [m]; 0: not (the arms keep Fig. 2.4's angle).
  double pull_up_m = 0;
  SourceLocation where;
  /// `controller external NAME`: a controller the embedding program registered
  /// (ukemi::ControllerRegistry, docs/library.md); `strategy` is then "external". Empty for a
  /// built-in strategy.
  std::string external;
  SourceLocation external_where;     ///< Where NAME is written.
  std::string external_source_line;  ///< That line, for the diagnostic's caret.
};

enum class ExpectationKind {
  kNoJointLimitHit,        ///< expect no joint limit hit
  kImuPeakBelow,           ///< expect imu peak < X g | m/s^2
  kTorquesWithinLimits,    ///< expect torques within limits
  kFallDetectedWithin,     ///< expect fall detected within T
  kNoFallDetected,         ///< expect no fall detected
  kFirstContactOn,         ///< expect first contact on {bodies}
  kAtRestBy,               ///< expect at rest by T
  kAtRestAfterImpact,      ///< expect at rest within T of impact
  kNoFallSingularity,      ///< expect no fall singularity at impact
  kMaxContactForceBelow,   ///< expect max contact force on BODY < F
  kComHeightAboveAtEnd,    ///< expect com height > H at end
  kFirstImpactWithin,      ///< expect first impact within [T1, T2]
  kHandsLandNearBip,       ///< expect hands land within D of bip
  kKChatterBelow,          ///< expect k chatter < X
  kQpFailuresBelow,        ///< expect qp failures < X %
  kAtRestAfterLastImpact,  ///< expect at rest within T of last impact
  kComRiseBelow,           ///< expect com rise < H after last impact
};

struct ExpectationSpec {
  ExpectationKind kind = ExpectationKind::kNoJointLimitHit;
  std::string text;  ///< The expectation as written, after `expect`.
  SourceLocation where;
  double limit = 0;   ///< In SI (m/s², s, N, m; a fraction for %); see `unit`.
  double limit2 = 0;  ///< Second bound where there is one (kFirstImpactWithin upper bound).
  std::string unit;   ///< SI unit of `limit` for reports: "m/s^2", "s", "N", "m".
  std::vector<std::string> bodies;  ///< kFirstContactOn; kMaxContactForceBelow (one).
  /// `expect ... for S1, S2`: the strategies it applies to (empty: all). Scenario::expectations
  /// holds only those that apply to the scenario's strategy.
  std::vector<std::string> strategies;
};

/// A name the scenario uses on its robot, and where it was written: ResolveScenario
/// (dsl/parse.h) checks it against the loaded robot, with a did-you-mean hint.
struct RobotNameRef {
  enum class Kind {
    kBody,            ///< A body or a merged link.
    kContactBody,     ///< One with collision geometry (first contact, max contact force).
    kBodyOrFrame,     ///< A body, merged link or named frame (push, impulse).
    kFrame,           ///< A named frame (imu).
    kJoint,           ///< A movable joint (gains).
    kRevoluteJoint,   ///< A joint given an angle or an angular velocity.
    kPrismaticJoint,  ///< A joint given a length or a velocity.
    kPosture,         ///< `posture NAME`: NAME.txt beside the URDF or in its parent folder.
  };
  Kind kind = Kind::kBody;
  std::string name;
  SourceLocation where;
  std::string source_line;  ///< The line `where` points into, for the diagnostic's caret.
};

struct Scenario {
  std::string name;  ///< From `scenario "..."`, or the file stem.
  std::string file;  ///< As given on the command line.
  WorldSpec world;
  ControllerSpec controller;
  std::vector<ExpectationSpec> expectations;
  VideoSpec video;  ///< Camera, resolution and frame rate for --video / --snapshot.

  /// `posture NAME`, loaded by ResolveScenario into world.robot.posture; nullopt: none.
  std::optional<RobotNameRef> posture;
  /// `posture "FILE.srdf" STATE`: the SRDF (resolved path) whose group state `posture` names;
  /// "" when `posture` names a posture file. Its location is `posture_srdf_where`.
  std::string posture_srdf;
  SourceLocation posture_srdf_where;
  /// `posture "FILE.txt"`: the posture file (resolved path); "" when `posture` names one found
  /// beside the URDF (or an SRDF state).
  std::string posture_file;
  /// `joint NAME = q` values [rad or m], applied over the posture file by ResolveScenario.
  /// world.robot.posture holds them already (without the posture file) after parsing.
  std::map<std::string, double> joint_overrides;
  /// Where each joint_overrides value is written (the `30 deg` of `joint NAME = 30 deg` or of
  /// `--set joint.NAME=30 deg`; the last one), for ResolveScenario's joint-limit check.
  std::map<std::string, RobotNameRef> joint_override_refs;
  /// Every body, joint and frame name the scenario uses, for ResolveScenario.
  std::vector<RobotNameRef> robot_names;
  /// The `vary` lines, then `--vary`, in order: the dimensions of `ukemi sweep` (one run of the
  /// scenario itself ignores them).
  std::vector<Variation> variations;
  /// The watchdog [s of wall time] (`--timeout`, LoadOptions::timeout_s): < 0, the default for
  /// the run's duration (DefaultTimeout); 0, none. Not part of the scenario's text.
  double timeout_s = -1;
};

}  // namespace ukemi
