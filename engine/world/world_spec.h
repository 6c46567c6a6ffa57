#pragma once
// Everything needed to build and run one simulated world, as plain data: the robot and its
// initial state, the environment surfaces, the timeline of pushes and impulses, and the
// simulation settings. The scenario language (dsl/) fills it; World (world.h) consumes it.
// Units are SI throughout; frames: world z up, gravity along −z.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/diagnostic.h"

namespace ukemi {

/// Compliant contact material (Simbody's Hunt–Crossley / Hertz model, ContactMaterial).
struct Material {
  double stiffness_pa = 1e7;      ///< Hertz (Young's-like) stiffness E [Pa].
  double dissipation_s_per_m = 1.0;  ///< Hunt–Crossley c [s/m].
  double static_friction = 0.8;   ///< μs
  double dynamic_friction = 0.7;  ///< μd
  double viscous_friction = 0.0;  ///< μv [s/m]
};

/// Linear stiffness [N/m] → Hertz stiffness [Pa]: the E for which a sphere of radius 5 cm
/// pushed 1 cm into the surface feels k·δ (f = 4/3·E·√(Rδ)·δ). See docs/scenario-language.md.
double HertzStiffnessFromLinear(double k_n_per_m);

enum class SurfaceKind {
  kGround,     ///< Half-space z < height.
  kPlane,      ///< Half-space below a plane through `position` with outward `normal`.
  kBox,        ///< A box welded to the world (tables, boxes, mattresses, walls of finite size).
  kMesh,       ///< A triangle mesh: refused by World (no sphere–mesh contact on Ground in Simbody 3.7).
};

struct SurfaceSpec {
  std::string name;
  SurfaceKind kind = SurfaceKind::kGround;
  double height = 0;                                   ///< Ground [m].
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< Plane point / box center [m].
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< Plane outward unit normal.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();      ///< Box full extents [m].
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();  ///< Box orientation.
  Material material;
  Eigen::Vector4d rgba{0.6, 0.6, 0.6, 1.0};
  SourceLocation where;
};

/// A force applied at a point of a body during [start, start + duration).
struct PushSpec {
  std::string body;  ///< Body, merged link or named frame.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< In that frame [m].
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< [N]
  bool force_in_world = true;  ///< false: `force` is expressed in the body frame (moves with it).
  double start_s = 0, duration_s = 0;
  SourceLocation where;
};

/// At `time_s`, the point's velocity changes by `delta_v` (world frame) through the impulse of
/// least kinetic energy that does it (an injected impact, thesis Fig. 3.10).
struct ImpulseSpec {
  std::string body;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d delta_v = Eigen::Vector3d::Zero();  ///< [m/s]
  double time_s = 0;
  SourceLocation where;
};

/// Servo gains for one joint: τ = K(q_ref − q) + B(q̇_ref − q̇), |τ| ≤ effort.
struct Gains {
  double K = 0;  ///< [N·m/rad] or [N/m]
  double B = 0;  ///< [N·m·s/rad] or [N·s/m]
};

/// Simbody's integrators. kSemiExplicitEuler is the only fixed-step one: steps of exactly
/// SimulationSettings::max_step_s, no error control (accuracy is ignored).
enum class IntegratorKind {
  kRungeKuttaMerson,
  kSemiExplicitEuler2,
  kRungeKutta3,
  kVerlet,
  kSemiExplicitEuler,
};

struct SimulationSettings {
  double duration_s = 3.0;
  /// Error control (docs/engine.md, Integrator: the metrics stay within 3.3 % of RK-Merson at
  /// 1e-6 on the reference scenes).
  double accuracy = 1e-3;
  IntegratorKind integrator = IntegratorKind::kSemiExplicitEuler2;
  double max_step_s = 5e-3;  ///< Also the fixed step of kSemiExplicitEuler.
  double control_period_s = 0.005;
  double record_period_s = 0.001;   ///< Recorder and IMU sample period.
  double friction_transition_velocity = 0.05;  ///< Simbody's v_t [m/s].
  double gravity = 9.81;
  double stop_stiffness = 0;  ///< Joint stop stiffness [N·m/rad]; 0: per-joint default.
  /// The watchdog: a run still going after this much wall time [s] is ended as a runtime
  /// failure that names the simulated time reached and where the wall time went. 0: none.
  double wall_timeout_s = 0;
};

struct RobotSpec {
  std::string urdf_path;  ///< Resolved path.
  SourceLocation where;
  std::map<std::string, double> posture;  ///< Joint → q [rad or m]; others 0.
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_rpy = Eigen::Vector3d::Zero();  ///< [rad]
  /// When set, the base height is chosen so that the lowest collision sphere touches
  /// `ground_clearance` above the ground (0: standing on it; 1 m: a 1 m drop). Overrides z.
  std::optional<double> ground_clearance = 0.0;
  Eigen::Vector3d base_linear_velocity = Eigen::Vector3d::Zero();   ///< World [m/s].
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();  ///< World [rad/s].
  std::map<std::string, double> joint_velocity;                     ///< Joint → q̇.
  std::map<std::string, Gains> gains;  ///< Per-joint overrides of the default stiff gains.
  double gain_scale = 1.0;  ///< Multiplies the default K (B by its square root: still critical).
  /// Multiplies every joint's effort limit (the servo's saturation), not its gains: "what if the
  /// motors were stronger" (docs/engine.md, the stiff drop).
  double effort_scale = 1.0;
  /// Joint → armature (reflected rotor inertia N²J) [kg·m² or kg], over the robot's
  /// rotor_inertia.txt.
  std::map<std::string, double> armature;
  std::string imu_frame = "imu";       ///< Named frame of the IMU (falls back to the root body).
  /// `repair inertia`: impossible inertias of moving bodies get the nearest valid one.
  bool repair_inertia = false;
  /// `armature from "FILE.xml"`: an MJCF file of the same robot whose joints' armature is used
  /// (resolved path; "" for none), and where it is written.
  std::string armature_file;
  SourceLocation armature_file_where;
  /// `fall controller "FILE"`: the fall controller's robot file (resolved path); "": looked up
  /// from the URDF (FindFallRobotFile).
  std::string fall_controller_file;
  Material material;                   ///< Of the robot's collision spheres.
};

struct WorldSpec {
  std::string name;
  RobotSpec robot;
  std::vector<SurfaceSpec> surfaces;
  std::vector<PushSpec> pushes;
  std::vector<ImpulseSpec> impulses;
  SimulationSettings sim;
};

/// Signed distance [m] from a world point to a surface (negative inside a box or below a plane);
/// 1e300 for a mesh (it carries no geometry here).
double SignedDistance(const SurfaceSpec& s, const Eigen::Vector3d& p);

}  // namespace ukemi
