// adaptive_mpc (thesis chapter 4, §4.4): after the impact, the preview (controller/preview) plans
// a CoM trajectory from the contacting hands and feet — their torque-limited force polytopes,
// the force distribution, one LMPC per contact — and the adaptive-gain QP tracks it with a CoM
// trajectory task beside a low-weight posture task, until the CoM is slower than 1 cm/s.
#include <cmath>
#include <cstdio>
#include <limits>

#include "controller/fall/fall_controller.h"
#include "controller/preview/preview.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The preview's limbs and their FDQP names (Eq. 4.23 balances rf/lf and rh/lh).
struct PreviewLimb {
  const char* limb;
  const char* fdqp;
};
constexpr PreviewLimb kPreviewLimbs[] = {
    {"left_hand", "lh"}, {"right_hand", "rh"}, {"left_foot", "lf"}, {"right_foot", "rf"}};

}  // namespace

void FallController::InitPreview() {
  if (config_.gains != GainStrategy::kAdaptiveMpc) return;
  preview::PreviewSettings p;
  p.horizon = config_.preview_horizon;
  p.step = config_.preview_step_s;
  p.threads = config_.preview_threads;
  p.qp_backend = config_.qp_backend;
  p.dump_dir = config_.qp_dump_dir;
  preview_ = std::make_unique<preview::Preview>(p);
  com_track_ = std::make_unique<tasks::ComTask>(Eigen::Vector3d::Zero());
  com_track_->weight = config_.preview_com_weight;
  com_track_->stiffness = config_.preview_com_stiffness;
  // Fig. 4.4–4.5: the linear momentum M ṡ and the gravity force M g, and their split per contact
  // (M ṡ⁰_c, M g_c of the last plan, Eq. 4.24–4.25) [N·s], [N].
  for (const char* what : {"momentum_", "gravity_"})
    for (const char* axis : {"x", "y", "z"}) log_.series_names.push_back(what + std::string(axis));
  for (const PreviewLimb& l : kPreviewLimbs)
    for (const char* what : {"momentum_", "gravity_"})
      for (const char* axis : {"x", "y", "z"})
        log_.series_names.push_back(what + std::string(l.limb) + "_" + axis);
  log_.series_names.push_back("preview_ms");
  log_.series_names.push_back("preview_ok");
}

std::vector<preview::PreviewContact> FallController::PreviewContacts(
    const SensorReadings& s, const RobotModel& model) const {
  std::vector<preview::PreviewContact> out;
  std::vector<const Limb*> owner(s.contacts.size(), nullptr);  // Each loaded contact's limb.
  for (size_t i = 0; i < s.contacts.size(); ++i)
    if (Loaded(s.contacts[i])) owner[i] = LimbOf(s, model, s.contacts[i]);
  for (const PreviewLimb& pl : kPreviewLimbs) {
    const auto it = robot_.limbs.find(pl.limb);
    if (it == robot_.limbs.end()) continue;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < s.contacts.size(); ++i)
      if (owner[i] == &it->second) normal += s.contacts[i].normal_W;
    if (normal.norm() < 1e-9) continue;  // Not in contact.
    preview::PreviewContact pc;
    pc.name = pl.fdqp;
    pc.frame = it->second.frame;
    pc.point = it->second.point;
    pc.joints = limb_joints_.at(pl.limb);
    pc.normal = normal.normalized();
    pc.friction = config_.friction;
    out.push_back(std::move(pc));
  }
  return out;
}

void FallController::PlanPreview(const SensorReadings& s, const RobotModel& model) {
  if (!preview_) return;
  if (plan_ && (tick_ - plan_tick_) < config_.preview_replan_ticks) return;
  const std::vector<preview::PreviewContact> contacts = PreviewContacts(s, model);
  preview::PreviewPlan plan =
      preview_->Plan(model, contacts, s.com, s.com_velocity, config_.gravity, s.t);
  log_.qp_solves += 1 + static_cast<long long>(contacts.size());  // The FDQP and the LMPCs.
  if (!plan.ok) {
    ++log_.qp_failures;  // The previous plan, if any, stays (its time keeps running).
    if (++preview_failures_ <= 20)
      log_.events.push_back({s.t, "preview failed: " + plan.failure +
                                      (plan_ ? "; previous plan kept" : "; no CoM task")});
    last_preview_ = std::move(plan);
    return;
  }
  if (!plan_) {
    char what[96];
    std::snprintf(what, sizeof what, "preview: %zu contacts, k = %.3g 1/s, %.2f ms",
                  contacts.size(), plan.fdqp.k, plan.total_ms);
    log_.events.push_back({s.t, what});
  }
  plan_ = std::make_unique<preview::PreviewPlan>(plan);
  last_preview_ = std::move(plan);
  plan_time_ = s.t;
  plan_tick_ = tick_;
}

std::vector<int> FallController::PreviewJoints() const {
  std::vector<int> joints;
  if (!plan_) return joints;
  for (const preview::PreviewContactPlan& c : plan_->contacts)
    for (const PreviewLimb& pl : kPreviewLimbs)
      if (c.name == pl.fdqp && c.polytope_ok)
        for (int j : limb_joints_.at(pl.limb)) joints.push_back(j);
  return joints;
}

const tasks::Task* FallController::TrackPreview(double t) {
  if (!plan_) return nullptr;
  // Eq. 4.31 sampled at the control rate: s(t), ṡ(t), s̈(t) since the plan.
  const preview::CenterOfMassTrajectory::State x = plan_->trajectory.Sample(t - plan_time_);
  com_track_->set_trajectory(x.s, x.sd, x.sdd);
  return com_track_.get();
}

void FallController::LogPreview(const SensorReadings& s, std::vector<double>& values) const {
  if (!preview_) return;
  // From the impact until rest: the totals every tick, the split of the last plan attempt when
  // its force distribution succeeded (a failed one's placeholders are not a split).
  const bool on = phase_enum_ == Phase::kImpact && last_preview_.has_value();
  const bool split = on && last_preview_->fdqp.ok();
  const double M = on ? last_preview_->mass : 0;
  for (int a = 0; a < 3; ++a) values.push_back(on ? M * s.com_velocity(a) : kNaN);
  for (int a = 0; a < 3; ++a) values.push_back(on ? M * config_.gravity(a) : kNaN);
  for (const PreviewLimb& pl : kPreviewLimbs) {
    const preview::PreviewContactPlan* c = nullptr;
    if (split)
      for (const preview::PreviewContactPlan& k : last_preview_->contacts)
        if (k.name == pl.fdqp && k.polytope_ok) c = &k;
    for (int a = 0; a < 3; ++a) values.push_back(c ? M * c->share.velocity(a) : kNaN);
    for (int a = 0; a < 3; ++a) values.push_back(c ? M * c->share.gravity(a) : kNaN);
  }
  values.push_back(on ? last_preview_->total_ms : kNaN);
  values.push_back(on ? (last_preview_->ok ? 1.0 : 0.0) : kNaN);
}

}  // namespace ukemi::fall
