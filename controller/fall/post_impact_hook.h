#pragma once
// The post-impact gain strategies on a robot without a fall-controller file (no landing limbs,
// no reshaping): thesis §3.4's 2-DoF pendulum. The servos hold the initial posture until an
// impact is detected (§3.5.1: a contact carrying > 1 N, or a joint-velocity jump larger than
// `velocity_jump` within one control period, as an impulse gives); from then on every joint
// complies (selected for the adaptive QP: the chains from the impact to the root are the whole
// robot here), q_ref = the configuration at the impact, q̇_ref = 0 (§3.3); at rest (every joint
// slower than `rest_speed` for `rest_hold_s`) the gains ramp back to the initial set (§3.5.2)
// without a torque step (gain_ramp.h).
//
//   standing ──impact──▶ impact ──at rest──▶ rest
#include <memory>
#include <string>

#include "controller/detection/impact_cues.h"
#include "controller/fall/compliance_stage.h"
#include "controller/fall/gain_ramp.h"
#include "controller/gains/adaptive_qp.h"
#include "controller/qp/qp.h"
#include "controller/tasks/tasks.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

struct PostImpactConfig {
  GainStrategy gains = GainStrategy::kAdaptive;  ///< oneshot, zero or adaptive.
  std::string qp_backend = "goldfarb_idnani";
  double period_s = 0.005;
  double velocity_jump = 1.0;                     ///< [rad/s] within one period: an impact.
  double hold_weight = 10, hold_stiffness = 100;  ///< As ComplianceConfig.
  double limit_horizon_s = 0;                     ///< As ComplianceConfig.
  double rest_speed = 0.01, rest_hold_s = 0.1, ramp_s = 0.5;  ///< [rad/s], [s], [s].
};

class PostImpactHook final : public ControlHook {
 public:
  PostImpactHook(PostImpactConfig config, const RobotModel& model);
  void Tick(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) override;
  std::string phase() const override { return phase_; }
  void Finish(ControllerLog& log) override { log = std::move(log_); }

 private:
  bool ImpactDetected(const SensorReadings& s);
  void Comply(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd);

  PostImpactConfig config_;
  std::unique_ptr<qp::QpSolver> solver_;
  std::unique_ptr<gains::AdaptiveQp> adaptive_;
  std::unique_ptr<tasks::PostureTask> hold_;
  std::string phase_ = "standing";
  Eigen::VectorXd K0_, B0_, q_ref_;
  GainRamp ramp_;
  detection::ImpactCues cues_;
  detection::ImpactCue cue_ = detection::ImpactCue::kNone;
  double cue_size_ = 0;
  double slow_since_ = -1;
  ControllerLog log_;
};

}  // namespace ukemi::fall
