#pragma once
// The fall controller's preview stage (adaptive_mpc; thesis chapter 4, §4.4): after the impact,
// the preview (controller/preview) plans a CoM trajectory from the contacting hands and feet —
// their torque-limited force polytopes, the force distribution, one LMPC per contact — which the
// adaptive-gain QP tracks with a CoM trajectory task beside a low-weight posture task.
#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/preview/preview.h"
#include "controller/robot/fall_robot.h"
#include "controller/tasks/tasks.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

class ImpactStage;

/// adaptive_mpc's preview (chapter 4).
struct PreviewConfig {
  /// LMPC steps N and step T [s] (§4.4: 15 and 15 ms), the ticks between two plans, the threads
  /// of the per-contact work (1: serial; Fig. 4.3).
  int horizon = 15;
  double step_s = 0.015;
  int replan_ticks = 1;
  int threads = 4;
  /// The adaptive QP's CoM trajectory task (weight, k_p [1/s²]) and, once a plan exists, the
  /// weight of its posture task ("relatively low", §4.4).
  double com_weight = 100, com_stiffness = 50, posture_weight = 1;
  /// preview::FdqpSettings::gravity_relax_weight (`contacts relax on`: kGravityRelaxWeight).
  double gravity_relax_weight = 0;
};

/// The weight `contacts relax on` gives an infeasible FDQP's gravity rows: 1 N of gravity left to
/// the other bodies costs as much as 1/s of k (w_k = 1 s, Eq. 4.23) [1/N²].
inline constexpr double kGravityRelaxWeight = 1;

/// Per landing limb, its own joints (indices), as the compliance stage selects them.
using LimbJoints = std::map<std::string, std::vector<int>>;

class PreviewStage {
 public:
  /// `robot` kept by the caller; `qp_backend`, `dump_dir` as the controller's; μ `friction`;
  /// `gravity` [m/s²]. Adds the preview's series to `log.series_names` (Fig. 4.4–4.5).
  PreviewStage(PreviewConfig config, const FallRobot& robot, const std::string& qp_backend,
               const std::string& dump_dir, double friction, const Eigen::Vector3d& gravity,
               ControllerLog& log);

  const PreviewConfig& config() const { return config_; }
  /// The preview's contacts at `s`: each of the hands and feet that a loaded contact belongs to
  /// (impact.LimbOf), its FDQP name (lh, rh, lf, rf), point, joints and mean normal.
  std::vector<preview::PreviewContact> Contacts(const SensorReadings& s, const RobotModel& model,
                                                const ImpactStage& impact,
                                                const LimbJoints& limb_joints) const;
  /// Plans at tick `tick` unless a plan younger than replan_ticks exists; a failure keeps the
  /// previous plan (counted and logged in `log`).
  void Plan(const SensorReadings& s, const RobotModel& model, int tick, const ImpactStage& impact,
            const LimbJoints& limb_joints, ControllerLog& log);
  /// The planned limbs' joints (those whose polytope was built).
  std::vector<int> Joints(const LimbJoints& limb_joints) const;
  /// The CoM trajectory task at t (Eq. 4.31 since the plan); null: no plan.
  const tasks::Task* Track(double t);
  /// The tick's series values (momentum, gravity and their split per contact, time, status);
  /// `on_impact`: in the impact phase (NaN otherwise, and before a first plan attempt).
  void Log(bool on_impact, const SensorReadings& s, std::vector<double>& values) const;
  bool has_plan() const { return plan_ != nullptr; }

 private:
  PreviewConfig config_;
  const FallRobot& robot_;
  double friction_;
  Eigen::Vector3d gravity_;
  std::unique_ptr<preview::Preview> preview_;
  std::unique_ptr<tasks::ComTask> com_track_;
  std::unique_ptr<preview::PreviewPlan> plan_;        ///< The plan tracked (last successful).
  std::optional<preview::PreviewPlan> last_preview_;  ///< The last attempt (logged).
  double plan_time_ = 0;
  int plan_tick_ = 0, failures_ = 0;
};

}  // namespace ukemi::fall
