#pragma once
// The benchmarked drop (drop_scenario.h) in MuJoCo, for scale. MuJoCo imports the hrp4like URDF
// itself (mj_loadXML); a wrapper URDF adds what URDF alone cannot say: a `world` root link
// (MuJoCo's world body) carrying a floor box, and a `floating` joint (MuJoCo: a free joint) to
// the waist. The servos are ukemi's law, τ = K(q_ref − q) − B·q̇ clamped to ±effort with
// DefaultStiffGains(joint, M_jj), M_jj from MuJoCo's own mass matrix at the initial pose,
// applied through qfrc_applied every step (ServoDamping::kExplicit). With MuJoCo's fixed-step
// semi-implicit Euler that law is unstable for the light wrist and ankle links (the joints
// chatter from round-off on), so ServoDamping::kImplicit moves B into the joints' `damping`,
// which Euler integrates implicitly, and clamps only K(q_ref − q). MuJoCo's headers stay in
// mujoco_drop.cc.
#include <map>
#include <memory>
#include <string>
#include <vector>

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
};

enum class ServoDamping { kExplicit, kImplicit };

class MujocoDrop {
 public:
  /// Writes the wrapper URDF to a temp dir (removed once loaded), compiles it with mj_loadXML,
  /// places the robot in `posture` with its lowest collision sphere `drop_height` [m] above the
  /// floor and computes the servo gains. Throws std::runtime_error with MuJoCo's message if the
  /// model does not load.
  MujocoDrop(const RobotDescription& robot, const std::map<std::string, double>& posture,
             double drop_height, double timestep_s, ServoDamping damping);
  ~MujocoDrop();
  MujocoDrop(const MujocoDrop&) = delete;
  MujocoDrop& operator=(const MujocoDrop&) = delete;

  /// Restores the initial state (cheap; not part of a timed run).
  void Reset();
  /// Steps from the current state until `duration_s` of simulated time.
  MujocoRunResult Run(double duration_s);

 private:
  struct Servo {
    int qpos_adr = 0, dof_adr = 0;
    double q_ref = 0, K = 0, B = 0, effort = 0;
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
