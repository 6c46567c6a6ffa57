#pragma once
// The fall controller's compliance stage (thesis §2.4, §3.3, §3.5): the gain strategies oneshot,
// zero and adaptive act on each landing limb's own joints, from 2–3 control ticks before its
// predicted impact (§3.5.1); from its detected impact on, the limb's references are its
// configuration then, and under adaptive the adaptive-gain QP (Eq. 3.22–3.26) sets its gains.
#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "controller/detection/impact_prediction.h"
#include "controller/fall/preview_stage.h"
#include "controller/fall/servo_references.h"
#include "controller/gains/adaptive_qp.h"
#include "controller/qp/qp.h"
#include "controller/robot/fall_robot.h"
#include "controller/tasks/tasks.h"
#include "controller/wbc/whole_body_qp.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

class ImpactStage;

/// What the landing limbs' servos do around the impact (§2.4, §3.3; docs/controller.md).
enum class GainStrategy {
  kStiff,     ///< Default gains throughout (Fig. 3.14's reference).
  kOneShot,   ///< P ÷ 1000, D ÷ 100 from 2–3 ticks before the predicted impact (§2.4).
  kZero,      ///< K = B = 0 from 2–3 ticks before the predicted impact.
  kAdaptive,  ///< Zero before the impact, then the adaptive-gain QP (Eq. 3.22–3.26).
  /// kAdaptive whose QP tracks the preview's CoM trajectory (chapter 4, controller/preview).
  kAdaptiveMpc,
};
/// "stiff", "oneshot", "zero", "adaptive", "adaptive_mpc"; nullopt for another name.
std::optional<GainStrategy> ParseGainStrategy(const std::string& name);
const char* ToString(GainStrategy g);
/// adaptive and adaptive_mpc: the adaptive-gain QP runs after the impact.
inline bool UsesAdaptiveQp(GainStrategy g) {
  return g == GainStrategy::kAdaptive || g == GainStrategy::kAdaptiveMpc;
}

/// The gain strategy and the adaptive QP's settings.
struct ComplianceConfig {
  GainStrategy gains = GainStrategy::kStiff;
  /// Gains change this long before a limb's predicted impact [s] (§3.5.1: "2 to 3 control loop
  /// time step"): 2.5 periods.
  double gain_lead_s = 0.0125;
  /// Adaptive QP: the posture task holding q_ref (§3.3.2's "important note": joint limits are
  /// kept by a high-weight posture task, not by constraints): weight, k_p [1/s²].
  double hold_weight = 10, hold_stiffness = 100;
  /// > 0: the adaptive QP also bounds its joints' accelerations so that their limits hold over
  /// this horizon [s] (gains::AdaptiveQpSettings::joint_limit_horizon; not the thesis's choice).
  double limit_horizon_s = 0;
  /// w_Δ of the adaptive QP's gain-rate term (gains::AdaptiveQpSettings::gain_rate_weight;
  /// not the thesis's): 0, none.
  double gain_rate_weight = 0;
  /// Stiff near a limit (gains::AdaptiveQpSettings::limit_stiffness, not the thesis's): a joint
  /// that could no longer stop short of a limit keeps at least the gain it had at detection.
  bool limit_stiff = false;
  /// gains::AdaptiveQpSettings::no_slip_relax_weight (FallControllerConfig's).
  double no_slip_relax_weight = 0;
  /// gains::AdaptiveQpSettings::monotone_stiffness (`gains monotone on`).
  bool monotone_stiffness = false;
  /// Each joint's K̄ and B̄ (Eq. 3.24) also within what a PD sampled at the control period keeps
  /// stable on its inertia with armature at the start (gains::StablePdBounds; `gains servo on`,
  /// not the thesis's, whose bounds are constants); false: the constants alone.
  bool servo_bounds = false;
};

class ComplianceStage {
 public:
  /// The limbs' own joints from `model` (those on the chain from the limb's body to the root
  /// that are not on the torso's, §3.3.2); the adaptive QP on `qp_backend`, Δt `period_s`.
  ComplianceStage(ComplianceConfig config, const FallRobot& robot, const RobotModel& model,
                  const std::string& qp_backend, double period_s);

  const ComplianceConfig& config() const { return config_; }
  bool stiff() const { return config_.gains == GainStrategy::kStiff; }
  /// At detection: the gains in force are the stable set the rest stage returns to.
  void Start(const ServoCommand& cmd);
  const Eigen::VectorXd& K0() const { return K0_; }
  /// The adaptive QP (adaptive and adaptive_mpc; null otherwise).
  const gains::AdaptiveQp* adaptive() const { return adaptive_.get(); }
  const Eigen::VectorXd& B0() const { return B0_; }
  const LimbJoints& limb_joints() const { return limb_joints_; }

  /// The strategy's gains on a limb's own joints, once (logged with `why`); stiff: nothing.
  void Soften(const std::string& limb, double t, const std::string& why, ServoCommand& cmd,
              ControllerLog& log);
  /// Soften each limb predicted to touch within gain_lead_s (§3.5.1).
  void SoftenBeforeImpact(double t, const detection::ImpactPrediction& prediction,
                          const std::vector<std::string>& names, ServoCommand& cmd,
                          ControllerLog& log);
  /// The limbs with a new impact contact (impact.LimbOf) land: softened, their references the
  /// configuration now (q̇_ref 0, §3.3). Returns whether the adaptive QP runs this tick.
  bool Land(const SensorReadings& s, const RobotModel& model, const ImpactStage& impact,
            ServoReferences& refs, ServoCommand& cmd, ControllerLog& log);
  /// Eq. 3.22–3.26 over the landed limbs' joints (and `preview`'s planned feet, §4.4, whose CoM
  /// trajectory task it then tracks); K and B written into `cmd`. The loaded contacts are its
  /// supports (μ `friction`); `dump_dir` non-empty: the problem is written there.
  void SolveAdaptive(const SensorReadings& s, const RobotModel& model, const Eigen::VectorXd& q_ref,
                     PreviewStage* preview, double friction, const std::string& dump_dir,
                     ServoCommand& cmd, ControllerLog& log);
  /// The limbs softened and landed so far.
  const std::set<std::string>& softened() const { return softened_; }
  const std::set<std::string>& landed() const { return landed_; }

 private:
  /// `a` with its per-joint K̄, B̄ from `model`'s inertias when config_.servo_bounds.
  gains::AdaptiveQpSettings ServoBounds(const RobotModel& model, gains::AdaptiveQpSettings a) const;
  ComplianceConfig config_;
  LimbJoints limb_joints_;  ///< The limb's own joints (indices).
  std::set<std::string> softened_, landed_;
  Eigen::VectorXd K0_, B0_;  ///< The servos' gains at detection (the stable set).
  std::unique_ptr<gains::AdaptiveQp> adaptive_;
  std::unique_ptr<qp::QpSolver> solver_;
  std::unique_ptr<tasks::PostureTask> hold_;
};

}  // namespace ukemi::fall
