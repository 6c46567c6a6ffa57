// The fall controller at the impact: which contacts are impacts, the landing limb of a contact,
// the fall-singularity measures at each limb's first contact (Def. 1, Eq. 2.1) and the impact
// prediction (§3.5.1).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "controller/fall/environment.h"
#include "controller/fall/fall_controller.h"
#include "controller/singularity/singularity.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {
namespace {

constexpr double kContactForce = 1.0;  // [N]: a contact that carries less is not counted.

}  // namespace

detection::ImpactCue FallController::UpdateImpactCues(const SensorReadings& s, double* size) {
  // §3.5.1: force sensors (a body that was not a support at detection), IMU, encoders. Standing,
  // nothing is an impact yet: the cues only keep their previous sample.
  double force = 0;
  if (phase_enum_ == Phase::kFalling)
    for (const ContactSample& c : s.contacts)
      if (IsImpact(c)) force = std::max(force, c.normal_force);
  return impact_cues_.Update(force, s.imu_specific_force, s.qd, size);
}

const std::string* FallController::ContactBody(const SensorReadings& s, const ContactSample& c) {
  return s.contact_bodies && c.contact_body >= 0 &&
                 static_cast<size_t>(c.contact_body) < s.contact_bodies->size()
             ? &(*s.contact_bodies)[static_cast<size_t>(c.contact_body)]
             : nullptr;
}

const Limb* FallController::LimbOf(const SensorReadings& s, const RobotModel& model,
                                   const ContactSample& c) const {
  // The contact's body first: by proximity alone, side_fall's left foot landing on its inner
  // edge was nearer the right sole's point (and became the right foot's impact), and table's
  // thighs touching the table's edge were nearer the hands hanging beside them.
  const std::string* body = ContactBody(s, c);
  const auto nearest = [&](bool by_body) -> const Limb* {
    const Limb* best_limb = nullptr;
    double best = by_body ? INFINITY : 0.15;
    for (const auto& [name, limb] : robot_.limbs) {
      if (by_body &&
          (!body || std::find(limb.chain.begin(), limb.chain.end(), *body) == limb.chain.end()))
        continue;
      const double d = (model.PointPosition(limb.frame, limb.point) - c.point_W).norm();
      if (d < best) {
        best = d;
        best_limb = &limb;
      }
    }
    return best_limb;
  };
  const Limb* owner = nearest(true);
  return owner ? owner : nearest(false);
}

bool FallController::Loaded(const ContactSample& c) { return c.normal_force > kContactForce; }

bool FallController::IsImpact(const ContactSample& c) const {
  if (!Loaded(c) || c.contact_body < 0) return false;  // < 0: not a robot body of the model.
  const auto b = static_cast<size_t>(c.contact_body);
  return b >= support_at_detection_.size() || !support_at_detection_[b];
}

void FallController::MeasureSingularity(const SensorReadings& s, const RobotModel& model) {
  // Def. 1 per impacting limb (the limb whose impact point is nearest the contact), with the
  // surface normal as the expected impact force; Eq. 2.1 over the impacting contacts.
  double min_angle = INFINITY;
  bool new_limb = false;
  std::set<std::string> loop_motors, loop_limbs;
  std::vector<Eigen::MatrixXd> jacobians;
  std::vector<Eigen::Vector3d> forces;
  for (const ContactSample& c : s.contacts) {
    if (!IsImpact(c)) continue;
    const Limb* nearest = LimbOf(s, model, c);
    if (!nearest || nearest->chain.size() < 2) continue;
    if (!measured_.count(nearest->name)) {
      measured_.insert(nearest->name);
      new_limb = true;
      // Def. 1 compares the lines between consecutive joints (the impacting body's joint and
      // its parent's, ...) with the force: the chain's first origin starts the polyline.
      std::vector<Eigen::Vector3d> origins;
      for (size_t k = 1; k < nearest->chain.size(); ++k)
        origins.push_back(model.PointPosition(nearest->chain[k], Eigen::Vector3d::Zero()));
      const Eigen::Vector3d first =
          model.PointPosition(nearest->chain.front(), Eigen::Vector3d::Zero());
      const singularity::LimbSingularity ls =
          singularity::LimbSingularityAngle(first, c.normal_W, origins);
      if (ls.valid) {
        min_angle = std::min(min_angle, ls.angle_deg);
        std::string lines;
        for (double a : ls.line_angles_deg)
          lines += (lines.empty() ? "" : ", ") + std::to_string(a);
        log_.events.push_back({s.t, "impact on " + nearest->name + ": Def. 1 angle " +
                                        std::to_string(ls.angle_deg) + " deg (lines " + lines +
                                        ")"});
      }
    }
    const Eigen::Vector3d p_F = wbc::PointInFrame(model, nearest->frame, c.point_W);
    jacobians.push_back(model.PointJacobian(nearest->frame, p_F));
    forces.push_back(c.normal_force * c.normal_W);
    for (const auto& j : nearest->comply) loop_motors.insert(j);
    loop_limbs.insert(nearest->name);
  }
  // Eq. 2.1 is the closed kinematic loop of several impacting limbs (one limb's several contact
  // points are Def. 1's business).
  if (new_limb && loop_limbs.size() >= 2 && !loop_motors.empty()) {
    std::vector<int> motors;
    for (const auto& j : loop_motors)
      motors.push_back(model.joint_velocity_offset() + JointIndex(model, j));
    const singularity::LoopSingularity loop =
        singularity::ClosedLoopSingularityAngle(jacobians, forces, motors);
    if (loop.valid) {
      min_angle = std::min(min_angle, loop.angle_deg);
      const int off = model.joint_velocity_offset();
      const std::string motor =
          loop.argmin >= off ? model.joint_names()[static_cast<size_t>(loop.argmin - off)] : "?";
      log_.events.push_back({s.t, "impact: Eq. 2.1 loop angle " + std::to_string(loop.angle_deg) +
                                      " deg (" + motor + ")"});
    }
  }
  if (std::isfinite(min_angle))
    log_.min_singularity_angle_deg =
        std::min(log_.min_singularity_angle_deg.value_or(INFINITY), min_angle);
}

double FallController::PredictImpact(const SensorReadings& s, const RobotModel& model) {
  // §3.5.1: time to the first contact of each landing limb; limbs already touching (the
  // supporting feet) are not impacts.
  // Standing, the limbs' velocities are finite differences of their positions (cheap, and enough
  // to keep the predictor's history warm); falling, their Jacobians give them exactly.
  const bool exact = phase_enum_ != Phase::kStanding;
  std::vector<detection::LimbState> limbs;
  const Eigen::VectorXd v = exact ? model.generalized_velocity() : Eigen::VectorXd();
  for (const auto& [name, limb] : robot_.limbs) {
    detection::LimbState ls;
    ls.name = name;
    ls.p_W = model.PointPosition(limb.frame, limb.point);
    auto& [t_prev, p_prev] = limb_history_[name];
    if (exact)
      ls.v_W = model.PointJacobian(limb.frame, limb.point) * v;
    else if (s.t > t_prev)
      ls.v_W = (ls.p_W - p_prev) / (s.t - t_prev);
    t_prev = s.t;
    p_prev = ls.p_W;
    for (const ContactSample& c : s.contacts)
      if (Loaded(c) && (c.point_W - ls.p_W).norm() < 0.1) ls.in_contact = true;
    limbs.push_back(ls);
  }
  prediction_names_.clear();
  for (const auto& l : limbs) prediction_names_.push_back(l.name);
  prediction_ = predictor_.Update(s.t, config_.gravity, limbs);
  return prediction_.time_to_impact();
}

}  // namespace ukemi::fall
