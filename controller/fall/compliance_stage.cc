// The compliance stage (thesis §2.4, §3.3, §3.5): the gain strategies on the landing limbs.
#include "controller/fall/compliance_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "controller/fall/adaptive_step.h"
#include "controller/fall/contacts.h"
#include "controller/fall/impact_stage.h"
#include "controller/gains/servo_bounds.h"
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

ComplianceStage::ComplianceStage(ComplianceConfig config, const FallRobot& robot,
                                 const RobotModel& model, const std::string& qp_backend,
                                 double period_s)
    : config_(config) {
  // A limb's own joints: those on the chain from its body to the root (§3.3.2) that are not on
  // the torso's, so that a hand does not soften the chest the other hand also hangs from.
  const std::vector<int> torso = gains::SelectImpactJoints(model, {robot.torso});
  for (const auto& [name, limb] : robot.limbs) {
    std::vector<int> own;
    for (int j : gains::SelectImpactJoints(model, {limb.frame}))
      if (!std::binary_search(torso.begin(), torso.end(), j)) own.push_back(j);
    limb_joints_[name] = std::move(own);
  }
  if (!UsesAdaptiveQp(config_.gains)) return;
  gains::AdaptiveQpSettings a;
  a.dt = period_s;
  a.joint_limit_horizon = config_.limit_horizon_s;
  a.gain_rate_weight = config_.gain_rate_weight;
  a.no_slip_relax_weight = config_.no_slip_relax_weight;
  a.monotone_stiffness = config_.monotone_stiffness;
  adaptive_ = std::make_unique<gains::AdaptiveQp>(ServoBounds(model, a));
  solver_ = qp::MakeQpSolver(qp_backend);
}

gains::AdaptiveQpSettings ComplianceStage::ServoBounds(const RobotModel& model,
                                                       gains::AdaptiveQpSettings a) const {
  // Eq. 3.24's K̄, B̄ per joint: the constants, or less where the joint's own inertia with
  // armature (the diagonal of H, Eq. 1.1) sampled every Δt could not follow them stably. H_jj
  // is the joint's smallest effective inertia (the body beyond it free), so the bound holds
  // whatever the contacts add after the impact.
  if (!config_.servo_bounds) return a;
  const int nj = model.num_joints(), off = model.joint_velocity_offset();
  const Eigen::MatrixXd H = model.MassMatrix();
  a.max_stiffness_per_joint.resize(nj);
  a.max_damping_per_joint.resize(nj);
  for (int j = 0; j < nj; ++j) {
    const gains::PdBounds b = gains::StablePdBounds(H(off + j, off + j), a.dt);
    a.max_stiffness_per_joint(j) = std::min(a.max_stiffness, b.K);
    a.max_damping_per_joint(j) = std::min(a.max_damping, b.B);
  }
  return a;
}

void ComplianceStage::Start(const ServoCommand& cmd) {
  K0_ = cmd.K;
  if (adaptive_ && config_.limit_stiff) {  // Stiff near a limit: the gains the fall started with
                                           // (AdaptiveQpSettings).
    gains::AdaptiveQpSettings a = adaptive_->settings();
    a.limit_stiffness = K0_;
    adaptive_ = std::make_unique<gains::AdaptiveQp>(a);
  }
  B0_ = cmd.B;
}

void ComplianceStage::Soften(const std::string& limb, double t, const std::string& why,
                             ServoCommand& cmd, ControllerLog& log) {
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
  log.events.push_back(
      {t, std::string(ToString(config_.gains)) + " gains on " + limb + " (" + why + ")"});
}

void ComplianceStage::SoftenBeforeImpact(double t, const detection::ImpactPrediction& prediction,
                                         const std::vector<std::string>& names, ServoCommand& cmd,
                                         ControllerLog& log) {
  // §3.5.1: the gains change 2–3 control periods before the predicted impact.
  for (size_t i = 0; i < prediction.limbs.size() && i < names.size(); ++i) {
    const detection::LimbImpact& l = prediction.limbs[i];
    if (l.touching || l.time_to_impact > config_.gain_lead_s) continue;
    char why[64];
    std::snprintf(why, sizeof why, "impact predicted in %.1f ms", 1e3 * l.time_to_impact);
    Soften(names[i], t, why, cmd, log);
  }
}

bool ComplianceStage::Land(const SensorReadings& s, const RobotModel& model,
                           const ImpactStage& impact, ServoReferences& refs, ServoCommand& cmd,
                           ControllerLog& log) {
  if (config_.gains == GainStrategy::kStiff) return false;
  // A limb lands at an impact contact (> 1 N, on a body that was not a support at detection)
  // that belongs to it (LimbOf, as for the singularity measure); from then on
  // its joints' reference is the configuration at its impact, q̇_ref = 0 (§3.3).
  const Eigen::VectorXd q = model.joint_q();
  for (const ContactSample& c : s.contacts) {
    if (!impact.IsImpact(c)) continue;
    const Limb* limb = impact.LimbOf(s, model, c);
    if (!limb || landed_.count(limb->name)) continue;
    landed_.insert(limb->name);
    Soften(limb->name, s.t, "impact detected", cmd, log);
    for (int j : limb_joints_.at(limb->name)) {
      refs.q_ref(j) = q(j);
      refs.qd_ref(j) = 0;
      if (refs.q_impact.size() == q.size()) refs.q_impact(j) = q(j);
    }
  }
  return UsesAdaptiveQp(config_.gains) && !landed_.empty();
}

void ComplianceStage::SolveAdaptive(const SensorReadings& s, const RobotModel& model,
                                    const Eigen::VectorXd& q_ref, PreviewStage* preview,
                                    double friction, const std::string& dump_dir, ServoCommand& cmd,
                                    ControllerLog& log) {
  // Eq. 3.22–3.26 over the landed limbs' joints: the QP chooses K and B so that the servos'
  // torques K e + B ė absorb the impact within the torque limits.
  std::vector<int> selected;
  for (const auto& name : landed_)
    for (int j : limb_joints_.at(name)) selected.push_back(j);
  if (preview)  // The planned feet comply too (§4.4).
    for (int j : preview->Joints(limb_joints_)) selected.push_back(j);
  std::sort(selected.begin(), selected.end());
  selected.erase(std::unique(selected.begin(), selected.end()), selected.end());
  if (selected.empty()) return;
  if (!hold_) {
    hold_ = std::make_unique<tasks::PostureTask>(model, q_ref);
    hold_->weight = config_.hold_weight;
    hold_->stiffness = config_.hold_stiffness;
  }
  hold_->set_target(q_ref);
  std::vector<const tasks::Task*> tasks = {hold_.get()};
  if (const tasks::Task* com = preview ? preview->Track(s.t) : nullptr) {
    tasks.push_back(com);  // §4.4: CoM trajectory, low posture weight.
    hold_->weight = preview->config().posture_weight;
  }
  AdaptiveGainStep(*adaptive_, *solver_, model, tasks, SupportContacts(s, model, friction),
                   selected, q_ref, s.t, dump_dir, cmd, log);
}

}  // namespace ukemi::fall
