// Post-impact compliance of the fall controller (thesis §2.4, §3.3, §3.5): the gain strategies
// oneshot, zero and adaptive act on each landing limb's own joints, from 2–3 control ticks
// before its predicted impact (§3.5.1) until the robot is at rest, when the gains ramp back to
// the default set (§3.5.2).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "controller/fall/adaptive_step.h"
#include "controller/fall/fall_controller.h"
#include "controller/qp/qp_io.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {

std::optional<GainStrategy> ParseGainStrategy(const std::string& name) {
  if (name == "stiff") return GainStrategy::kStiff;
  if (name == "oneshot") return GainStrategy::kOneShot;
  if (name == "zero") return GainStrategy::kZero;
  if (name == "adaptive") return GainStrategy::kAdaptive;
  if (name == "adaptive_mpc") return GainStrategy::kAdaptiveMpc;
  return std::nullopt;
}

const char* ToString(GainStrategy g) {
  switch (g) {
    case GainStrategy::kStiff:
      return "stiff";
    case GainStrategy::kOneShot:
      return "oneshot";
    case GainStrategy::kZero:
      return "zero";
    case GainStrategy::kAdaptive:
      return "adaptive";
    case GainStrategy::kAdaptiveMpc:
      return "adaptive_mpc";
  }
  return "?";
}

void FallController::InitCompliance(const RobotModel& model) {
  // A limb's own joints: those on the chain from its body to the root (§3.3.2) that are not on
  // the torso's, so that a hand does not soften the chest the other hand also hangs from.
  const std::vector<int> torso = gains::SelectImpactJoints(model, {robot_.torso});
  for (const auto& [name, limb] : robot_.limbs) {
    std::vector<int> own;
    for (int j : gains::SelectImpactJoints(model, {limb.frame}))
      if (!std::binary_search(torso.begin(), torso.end(), j)) own.push_back(j);
    limb_joints_[name] = std::move(own);
  }
  if (!UsesAdaptiveQp(config_.gains)) return;
  InitPreview();
  gains::AdaptiveQpSettings a;
  a.dt = config_.period_s;
  a.joint_limit_horizon = config_.limit_horizon_s;
  a.gain_rate_weight = config_.gain_rate_weight;
  adaptive_ = std::make_unique<gains::AdaptiveQp>(a);
  adaptive_solver_ = qp::MakeQpSolver(config_.qp_backend);
}

void FallController::Soften(const std::string& limb, double t, const std::string& why,
                            ServoCommand& cmd) {
  if (config_.gains == GainStrategy::kStiff || softened_.count(limb)) return;
  softened_.insert(limb);
  for (int j : limb_joints_.at(limb)) {
    if (config_.gains == GainStrategy::kOneShot) {  // §2.4: P ÷ 1000, D ÷ 100.
      cmd.K(j) = K0_(j) / 1000;
      cmd.B(j) = B0_(j) / 100;
    } else {  // zero, and adaptive until its QP runs at the detected impact (§3.3).
      cmd.K(j) = 0;
      cmd.B(j) = 0;
    }
  }
  log_.events.push_back(
      {t, std::string(ToString(config_.gains)) + " gains on " + limb + " (" + why + ")"});
}

void FallController::SoftenBeforeImpact(double t, ServoCommand& cmd) {
  // §3.5.1: the gains change 2–3 control periods before the predicted impact.
  for (size_t i = 0; i < prediction_.limbs.size() && i < prediction_names_.size(); ++i) {
    const detection::LimbImpact& l = prediction_.limbs[i];
    if (l.touching || l.time_to_impact > config_.gain_lead_s) continue;
    char why[64];
    std::snprintf(why, sizeof why, "impact predicted in %.1f ms", 1e3 * l.time_to_impact);
    Soften(prediction_names_[i], t, why, cmd);
  }
}

void FallController::ComplyLanded(const SensorReadings& s, const RobotModel& model,
                                  ServoCommand& cmd) {
  if (config_.gains == GainStrategy::kStiff) return;
  // A limb lands at an impact contact (> 1 N, on a body that was not a support at detection)
  // that belongs to it (LimbOf, as for the singularity measure); from then on
  // its joints' reference is the configuration at its impact, q̇_ref = 0 (§3.3).
  const Eigen::VectorXd q = model.joint_q();
  for (const ContactSample& c : s.contacts) {
    if (!IsImpact(c)) continue;
    const Limb* limb = LimbOf(s, model, c);
    if (!limb || landed_.count(limb->name)) continue;
    landed_.insert(limb->name);
    Soften(limb->name, s.t, "impact detected", cmd);
    for (int j : limb_joints_.at(limb->name)) {
      q_ref_(j) = q(j);
      qd_ref_(j) = 0;
      if (q_impact_.size() == q.size()) q_impact_(j) = q(j);
    }
  }
  if (!UsesAdaptiveQp(config_.gains) || landed_.empty()) return;
  if (phase_enum_ == Phase::kImpact) PlanPreview(s, model);  // adaptive_mpc only.
  SolveAdaptive(s, model, cmd);
}

void FallController::SolveAdaptive(const SensorReadings& s, const RobotModel& model,
                                   ServoCommand& cmd) {
  // Eq. 3.22–3.26 over the landed limbs' joints: the QP chooses K and B so that the servos'
  // torques K e + B ė absorb the impact within the torque limits.
  std::vector<int> selected;
  for (const auto& name : landed_)
    for (int j : limb_joints_.at(name)) selected.push_back(j);
  for (int j : PreviewJoints()) selected.push_back(j);  // The planned feet comply too (§4.4).
  std::sort(selected.begin(), selected.end());
  selected.erase(std::unique(selected.begin(), selected.end()), selected.end());
  if (selected.empty()) return;
  if (!hold_) {
    hold_ = std::make_unique<tasks::PostureTask>(model, q_ref_);
    hold_->weight = config_.hold_weight;
    hold_->stiffness = config_.hold_stiffness;
  }
  hold_->set_target(q_ref_);
  std::vector<const tasks::Task*> tasks = {hold_.get()};
  if (const tasks::Task* com = TrackPreview(s.t)) {  // §4.4: CoM trajectory, low posture weight.
    tasks.push_back(com);
    hold_->weight = config_.preview_posture_weight;
  }
  AdaptiveGainStep(*adaptive_, *adaptive_solver_, model, tasks, SupportContacts(s, model), selected,
                   q_ref_, s.t, tick_ % 10 == 0 ? config_.qp_dump_dir : "", cmd, log_);
}

void FallController::Rest(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) {
  // §4.4: "the weight of the posture task is increased and the CoM trajectory is updated to a
  // fixed set-point task at the current CoM position. We then stop the adaptive-QP and revert
  // to the standard QP whole-body controller"; §3.5.2: the gains go back to a stable set (the
  // ones at detection), here without a torque step (GainRamp). Under stiff the ramp keeps the
  // gains and the references' torques as they are.
  if (!ramp_.started()) {
    const Eigen::VectorXd q = model.joint_q();
    ramp_.Start(s.t, cmd, q, K0_, B0_, config_.ramp_s);  // cmd.q_ref: the impact phase's q_ref_.
    q_ref_ = q;
    qd_ref_.setZero();
    posture_->set_target(q);
    posture_->weight = config_.rest_posture_weight;
    com_->set_target(s.com);
    com_->weight = config_.rest_com_weight;
    com_->dim_weight.resize(0);  // All three axes.
    log_.events.push_back(
        {s.t, "at rest: the standard QP resumes, gains ramp back to the default set"});
  }
  posture_->set_reference_state(q_ref_, qd_ref_);
  SolveAndIntegrate(s, model, {posture_.get(), com_.get()}, cmd);
  ramp_.Apply(s.t, cmd);
}

bool AdaptiveGainStep(const gains::AdaptiveQp& adaptive, qp::QpSolver& solver,
                      const RobotModel& model, const std::vector<const tasks::Task*>& tasks,
                      const std::vector<wbc::SupportContact>& contacts,
                      const std::vector<int>& selected, const Eigen::VectorXd& q_ref, double t,
                      const std::string& dump_dir, ServoCommand& cmd, ControllerLog& log) {
  gains::AdaptiveProblem p;
  try {
    p = adaptive.Build(model, tasks, contacts, selected, q_ref, Eigen::VectorXd::Zero(q_ref.size()),
                       {}, {cmd.K, cmd.B});
  } catch (const std::exception& e) {
    ++log.qp_failures;
    log.events.push_back({t, std::string("adaptive qp not built: ") + e.what()});
    return false;
  }
  if (!dump_dir.empty()) qp::DumpQpProblem(p.qp, dump_dir, "adaptive", t);
  const qp::QpResult r = solver.Solve(p.qp);
  ++log.qp_solves;
  log.qp_solve_ms.push_back(r.solve_time_ms);
  if (!r.ok() || r.x.size() != p.qp.num_variables() || !r.x.allFinite()) {
    ++log.qp_failures;  // The previous gains stay (§3.3.2).
    if (log.qp_failures <= 20)
      log.events.push_back(
          {t, std::string("adaptive qp ") + qp::ToString(r.status) + ": previous gains kept"});
    return false;
  }
  const gains::AdaptiveGains g = gains::AdaptiveQp::Decode(model, p, r.x);
  for (size_t i = 0; i < p.selected.size(); ++i) {
    cmd.K(p.selected[i]) = g.K(static_cast<Eigen::Index>(i));
    cmd.B(p.selected[i]) = g.B(static_cast<Eigen::Index>(i));
  }
  return true;
}

}  // namespace ukemi::fall
