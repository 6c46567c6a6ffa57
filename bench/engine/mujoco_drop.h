#pragma once
// The benchmarked drop (drop_scenario.h) in MuJoCo, for scale. MuJoCo imports ukemi's model of
// the robot written as URDF (SphereModelUrdf: the same bodies, inertias, joints and contact
// spheres) with mj_loadXML; a wrapper URDF adds what URDF alone cannot say: a `world` root link
// (MuJoCo's world body) carrying a floor box, and a `floating` joint (MuJoCo: a free joint) to
// the root body. Each joint's armature (rotor_inertia.txt) becomes MuJoCo's `dof_armature`.
// The servos are ukemi's law, τ = K(q_ref − q) − B·q̇ clamped to ±effort (× effort scale) with
// DefaultStiffGains(joint, M_jj), M_jj from MuJoCo's own mass matrix (with armature) at the
// initial pose, through qfrc_applied every step:
//  - kExplicit: the whole law explicit.
//  - kImplicit: B moved into the joints' `damping` (integrated implicitly by MuJoCo's Euler),
//    only K(q_ref − q) clamped: the damping torque is unbounded (not a saturated robot).
//  - kImplicitClamped: `damping` = B as well, and qfrc_applied = clamp(K e − B q̇) + B q̇, so the
//    torque at the step's start velocity is exactly the saturated law while the damping is still
//    integrated implicitly (its difference from the clamped law is B·(q̇ₜ − q̇ₜ₊ₕ)).
// MuJoCo's headers stay in mujoco_drop.cc.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/robot/robot_description.h"

struct mjModel_;
struct mjData_;

namespace ukemi::bench {

struct MujocoRunResult {
  double sim_s = 0;           ///< Simulated time reached [s].
  long long steps = 0;        ///< mj_step calls.
  /// State time of the first step with a robot–floor contact [s]; −1: none.
  double first_impact_s = -1;
  bool finite = true;         ///< No NaN/Inf in qpos/qvel at the end.
  /// Largest |q̇| of any servoed joint before the first impact [rad/s]: ≈ 0 in a clean free
  /// fall (nothing loads the joints), large when the servos chatter.
  double fall_qd_max = 0;
  double end_base_z = 0;  ///< Height of the base (waist) origin at the end [m].
  /// Horizontal distance the base moved from the first impact to the end [m] (slip and rocking).
  double slide_m = 0;
  /// The state at each requested probe time (first step at or after it).
  struct Probe {
    double t = 0;
    Eigen::Vector3d base_p = Eigen::Vector3d::Zero();
    double tilt_rad = 0;           ///< Angle of the base's z axis from the vertical.
    std::vector<double> q;         ///< Per servoed joint, in RobotDescription::JointNames order.
  };
  std::vector<Probe> probes;
  std::vector<double> saturated_s;   ///< Per servoed joint: time with |τ| at the effort limit.
  std::vector<bool> hit_limit;       ///< Per servoed joint: q went past a limit.
};

enum class ServoDamping { kExplicit, kImplicit, kImplicitClamped };

class MujocoDrop {
 public:
  /// Writes the wrapper URDF to a temp dir (removed once loaded), compiles it with mj_loadXML,
  /// places the robot in `posture` with its lowest collision sphere `drop_height` [m] above the
  /// floor and computes the servo gains. Throws std::runtime_error with MuJoCo's message if the
  /// model does not load.
  MujocoDrop(const RobotDescription& robot, const std::map<std::string, double>& posture,
             double drop_height, double timestep_s, ServoDamping damping,
             double effort_scale = 1.0);
  ~MujocoDrop();
  MujocoDrop(const MujocoDrop&) = delete;
  MujocoDrop& operator=(const MujocoDrop&) = delete;

  /// Restores the initial state (cheap; not part of a timed run).
  void Reset();
  /// Steps from the current state until `duration_s` of simulated time, probing the state at
  /// `probe_times` (ascending).
  MujocoRunResult Run(double duration_s, const std::vector<double>& probe_times = {});

 private:
  struct Servo {
    int qpos_adr = 0, dof_adr = 0;
    double q_ref = 0, K = 0, B = 0, effort = 0, lower = 0, upper = 0;
    bool has_limits = false;
  };
  struct ModelDeleter {
    void operator()(mjModel_* m) const;
  };
  struct DataDeleter {
    void operator()(mjData_* d) const;
  };
  std::unique_ptr<mjModel_, ModelDeleter> m_;
  std::unique_ptr<mjData_, DataDeleter> d_;  // After m_: destroyed first.
  std::vector<double> qpos0_;
  std::vector<Servo> servos_;
  ServoDamping damping_;
  int free_qpos_ = -1;
};

/// The wrapper URDF text: `urdf` plus a `world` link with a 20 × 20 × 1 m floor box (top at
/// z = 0) and a floating joint `world` → `root_link`.
std::string FloatingBaseWrapperUrdf(const std::string& urdf, const std::string& root_link);

}  // namespace ukemi::bench
