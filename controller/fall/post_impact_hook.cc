#include "controller/fall/post_impact_hook.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "controller/fall/adaptive_step.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {

PostImpactHook::PostImpactHook(PostImpactConfig config, const RobotModel& model)
    : config_(std::move(config)) {
  solver_ = qp::MakeQpSolver(config_.qp_backend);
  if (!solver_)
    throw std::invalid_argument("PostImpactHook: unknown QP backend '" + config_.qp_backend + "'");
  gains::AdaptiveQpSettings a;
  a.dt = config_.period_s;
  a.joint_limit_horizon = config_.limit_horizon_s;
  adaptive_ = std::make_unique<gains::AdaptiveQp>(a);
  log_.qp_backend = solver_->name();
  q_ref_ = model.joint_q();
  detection::ImpactCueSettings cue;
  cue.joint_velocity_jump = config_.velocity_jump;
  cues_ = detection::ImpactCues(cue);
}

bool PostImpactHook::ImpactDetected(const SensorReadings& s) {
  // §3.5.1's cues (detection::ImpactCues), with every contact counted (no supports here) and
  // this hook's joint-velocity threshold (an impulse on a fixed-base robot).
  double force = 0;
  for (const ContactSample& c : s.contacts) force = std::max(force, c.normal_force);
  double size = 0;
  cue_ = cues_.Update(force, s.imu_specific_force, s.qd, &size);
  cue_size_ = size;
  return cue_ != detection::ImpactCue::kNone;
}

void PostImpactHook::Comply(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) {
  if (!UsesAdaptiveQp(config_.gains)) return;  // oneshot, zero: set at the impact.
  // Eq. 3.22–3.26 over every joint, no contact; the hold posture task keeps the joints near
  // q_ref (the thesis's high-weight posture task in place of joint-limit rows).
  std::vector<int> selected(static_cast<size_t>(model.num_joints()));
  std::iota(selected.begin(), selected.end(), 0);
  if (!hold_) {
    hold_ = std::make_unique<tasks::PostureTask>(model, q_ref_);
    hold_->weight = config_.hold_weight;
    hold_->stiffness = config_.hold_stiffness;
  }
  AdaptiveGainStep(*adaptive_, *solver_, model, {hold_.get()}, {}, selected, q_ref_, s.t, "", cmd,
                   log_);
}

void PostImpactHook::Tick(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) {
  if (phase_ == "standing") {
    if (ImpactDetected(s)) {
      phase_ = "impact";
      K0_ = cmd.K;
      B0_ = cmd.B;
      q_ref_ = model.joint_q();
      char what[96];
      std::snprintf(what, sizeof what, "impact (%s: %.4g): %s gains on every joint",
                    detection::ToString(cue_), cue_size_, ToString(config_.gains));
      log_.events.push_back({s.t, what});
      if (config_.gains == GainStrategy::kOneShot) {  // §2.4: P ÷ 1000, D ÷ 100.
        cmd.K = K0_ / 1000;
        cmd.B = B0_ / 100;
      } else {
        cmd.K.setZero();
        cmd.B.setZero();
      }
    }
  }
  if (phase_ == "impact") {
    cmd.q_ref = q_ref_;
    cmd.qd_ref.setZero();
    Comply(s, model, cmd);
    if (s.qd.cwiseAbs().maxCoeff() < config_.rest_speed) {
      if (slow_since_ < 0) slow_since_ = s.t;
      if (s.t - slow_since_ >= config_.rest_hold_s) {
        phase_ = "rest";
        ramp_.Start(s.t, cmd, model.joint_q(), K0_, B0_, config_.ramp_s);
        q_ref_ = model.joint_q();
        log_.events.push_back({s.t, "at rest: gains ramp back to the default set"});
      }
    } else {
      slow_since_ = -1;
    }
  }
  if (phase_ == "rest") {
    // §3.5.2: back to the initial gains, linearly, around the configuration at rest, keeping
    // the servos' torque at rest (GainRamp).
    cmd.q_ref = q_ref_;
    cmd.qd_ref.setZero();
    ramp_.Apply(s.t, cmd);
  }
}

}  // namespace ukemi::fall
