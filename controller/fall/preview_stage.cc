// adaptive_mpc's preview stage (thesis chapter 4, §4.4).
#include "controller/fall/preview_stage.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "controller/fall/contacts.h"
#include "controller/fall/impact_stage.h"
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

PreviewStage::PreviewStage(PreviewConfig config, const FallRobot& robot,
                           const std::string& qp_backend, const std::string& dump_dir,
                           double friction, const Eigen::Vector3d& gravity, ControllerLog& log)
    : config_(config), robot_(robot), friction_(friction), gravity_(gravity) {
  preview::PreviewSettings p;
  p.horizon = config_.horizon;
  p.step = config_.step_s;
  p.threads = config_.threads;
  p.qp_backend = qp_backend;
  p.dump_dir = dump_dir;
  p.fdqp.gravity_relax_weight = config_.gravity_relax_weight;
  preview_ = std::make_unique<preview::Preview>(p);
  com_track_ = std::make_unique<tasks::ComTask>(Eigen::Vector3d::Zero());
  com_track_->weight = config_.com_weight;
  com_track_->stiffness = config_.com_stiffness;
  // Fig. 4.4–4.5: the linear momentum M ṡ and the gravity force M g, and their split per contact
  // (M ṡ⁰_c, M g_c of the last plan, Eq. 4.24–4.25) [N·s], [N].
  for (const char* what : {"momentum_", "gravity_"})
    for (const char* axis : {"x", "y", "z"}) log.series_names.push_back(what + std::string(axis));
  for (const PreviewLimb& l : kPreviewLimbs)
    for (const char* what : {"momentum_", "gravity_"})
      for (const char* axis : {"x", "y", "z"})
        log.series_names.push_back(what + std::string(l.limb) + "_" + axis);
  log.series_names.push_back("preview_ms");
  log.series_names.push_back("preview_ok");
}

std::vector<preview::PreviewContact> PreviewStage::Contacts(const SensorReadings& s,
                                                            const RobotModel& model,
                                                            const ImpactStage& impact,
                                                            const LimbJoints& limb_joints) const {
  std::vector<preview::PreviewContact> out;
  std::vector<const Limb*> owner(s.contacts.size(), nullptr);  // Each loaded contact's limb.
  for (size_t i = 0; i < s.contacts.size(); ++i)
    if (Loaded(s.contacts[i])) owner[i] = impact.LimbOf(s, model, s.contacts[i]);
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
    pc.joints = limb_joints.at(pl.limb);
    pc.normal = normal.normalized();
    pc.friction = friction_;
    out.push_back(std::move(pc));
  }
  return out;
}

void PreviewStage::Plan(const SensorReadings& s, const RobotModel& model, int tick,
                        const ImpactStage& impact, const LimbJoints& limb_joints,
                        ControllerLog& log) {
  if (plan_ && (tick - plan_tick_) < config_.replan_ticks) return;
  const std::vector<preview::PreviewContact> contacts = Contacts(s, model, impact, limb_joints);
  // No limb in contact (between bounces): nothing to plan and no QP to solve; the previous plan,
  // if any, stays.
  if (contacts.empty()) return;
  preview::PreviewPlan plan = preview_->Plan(model, contacts, s.com, s.com_velocity, gravity_, s.t);
  log.qp_solves += 1 + static_cast<long long>(contacts.size());  // The FDQP and the LMPCs.
  if (plan.ok && plan.fdqp.gravity_relaxed) ++log.qp_relaxed;    // A failed plan is a failure.
  if (!plan.ok) {
    ++log.qp_failures;  // The previous plan, if any, stays (its time keeps running).
    if (++failures_ <= 20)
      log.events.push_back({s.t, "preview failed: " + plan.failure +
                                     (plan_ ? "; previous plan kept" : "; no CoM task")});
    last_preview_ = std::move(plan);
    return;
  }
  if (!plan_) {
    char what[96];
    std::snprintf(what, sizeof what, "preview: %zu contacts, k = %.3g 1/s, %.2f ms",
                  contacts.size(), plan.fdqp.k, plan.total_ms);
    log.events.push_back({s.t, what});
  }
  plan_ = std::make_unique<preview::PreviewPlan>(plan);
  last_preview_ = std::move(plan);
  plan_time_ = s.t;
  plan_tick_ = tick;
}

std::vector<int> PreviewStage::Joints(const LimbJoints& limb_joints) const {
  std::vector<int> joints;
  if (!plan_) return joints;
  for (const preview::PreviewContactPlan& c : plan_->contacts)
    for (const PreviewLimb& pl : kPreviewLimbs)
      if (c.name == pl.fdqp && c.polytope_ok)
        for (int j : limb_joints.at(pl.limb)) joints.push_back(j);
  return joints;
}

const tasks::Task* PreviewStage::Track(double t) {
  if (!plan_) return nullptr;
  // Eq. 4.31 sampled at the control rate: s(t), ṡ(t), s̈(t) since the plan.
  const preview::CenterOfMassTrajectory::State x = plan_->trajectory.Sample(t - plan_time_);
  com_track_->set_trajectory(x.s, x.sd, x.sdd);
  return com_track_.get();
}

void PreviewStage::Log(bool on_impact, const SensorReadings& s, std::vector<double>& values) const {
  // From the impact until rest: the totals every tick, the split of the last plan attempt when
  // its force distribution succeeded (a failed one's placeholders are not a split).
  const bool on = on_impact && last_preview_.has_value();
  const bool split = on && last_preview_->fdqp.ok();
  const double M = on ? last_preview_->mass : 0;
  for (int a = 0; a < 3; ++a) values.push_back(on ? M * s.com_velocity(a) : kNaN);
  for (int a = 0; a < 3; ++a) values.push_back(on ? M * gravity_(a) : kNaN);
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
