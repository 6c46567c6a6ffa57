// The impact stage: cues, impact contacts and their limbs, the singularity measures (Def. 1,
// Eq. 2.1) and the impact prediction (§3.5.1).
#include "controller/fall/impact_stage.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "controller/fall/contacts.h"
#include "controller/singularity/singularity.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {
namespace {

/// The limbs landing this long after the first impact still get their singularity measured [s].
constexpr double kLaterLimbs_s = 0.3;

detection::ImpactCueSettings CueSettings() {
  // Force sensors and IMU. Not the encoders: the gain strategies zero a limb's gains before its
  // impact and its joints then swing, which that cue takes for an impact (docs/controller.md,
  // Impact cues).
  detection::ImpactCueSettings c;
  c.joint_velocity_jump = std::numeric_limits<double>::infinity();
  return c;
}

}  // namespace

ImpactStage::ImpactStage(ImpactConfig config, const FallRobot& robot,
                         const std::vector<PlanarSurface>& surfaces, const RobotModel& model,
                         const Eigen::Vector3d& gravity)
    : config_(config),
      robot_(robot),
      gravity_(gravity),
      predictor_(surfaces),
      cues_(CueSettings()) {
  airborne_arm_joint_.assign(model.joint_names().size(), 0);
  for (int side = 0; side < 2; ++side)
    for (const auto& j : robot_.arm_joints[side])
      airborne_arm_joint_[static_cast<size_t>(JointIndex(model, j))] = side + 1;
}

void ImpactStage::RecordSupports(const SensorReadings& s) {
  support_at_detection_.assign(s.contact_bodies ? s.contact_bodies->size() : 0, false);
  for (const ContactSample& c : s.contacts)
    if (Loaded(c) && c.contact_body >= 0)
      support_at_detection_[static_cast<size_t>(c.contact_body)] = true;
}

bool ImpactStage::IsImpact(const ContactSample& c) const {
  if (!Loaded(c) || c.contact_body < 0) return false;  // < 0: not a robot body of the model.
  const auto b = static_cast<size_t>(c.contact_body);
  return b >= support_at_detection_.size() || !support_at_detection_[b];
}

detection::ImpactCue ImpactStage::UpdateCues(const SensorReadings& s, bool falling, double* size) {
  // §3.5.1: force sensors (a body that was not a support at detection), IMU, encoders. Standing,
  // nothing is an impact yet: the cues only keep their previous sample.
  double force = 0;
  if (falling)
    for (const ContactSample& c : s.contacts)
      if (IsImpact(c)) force = std::max(force, c.normal_force);
  return cues_.Update(force, s.imu_specific_force, s.qd, size);
}

const Limb* ImpactStage::LimbOf(const SensorReadings& s, const RobotModel& model,
                                const ContactSample& c) const {
  // The contact's body first: by proximity alone, a foot landing on its inner edge can be
  // nearer the other sole's point, and thighs touching a table's edge nearer the hands hanging
  // beside them (docs/controller.md, Fall-singularity measures).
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

void ImpactStage::Begin(const SensorReadings& s, const RobotModel& model, detection::ImpactCue cue,
                        double size, ServoReferences& refs, ControllerLog& log) {
  impact_time_ = s.t;
  refs.q_impact = refs.q_ref;
  MeasureSingularity(s, model, log);
  char what[96];
  std::snprintf(what, sizeof what, "impact (%s: %.4g %s)", detection::ToString(cue), size,
                cue == detection::ImpactCue::kContact ? "N"
                : cue == detection::ImpactCue::kImu   ? "m/s^2 in one period"
                                                      : "rad/s in one period");
  log.events.push_back({s.t, what});
}

void ImpactStage::MeasureLaterLimbs(const SensorReadings& s, const RobotModel& model,
                                    ControllerLog& log) {
  if (s.t - impact_time_ <= kLaterLimbs_s) MeasureSingularity(s, model, log);
}

void ImpactStage::MeasureSingularity(const SensorReadings& s, const RobotModel& model,
                                     ControllerLog& log) {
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
        log.events.push_back({s.t, "impact on " + nearest->name + ": Def. 1 angle " +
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
      log.events.push_back({s.t, "impact: Eq. 2.1 loop angle " + std::to_string(loop.angle_deg) +
                                     " deg (" + motor + ")"});
    }
  }
  if (std::isfinite(min_angle))
    log.min_singularity_angle_deg =
        std::min(log.min_singularity_angle_deg.value_or(INFINITY), min_angle);
}

double ImpactStage::PredictImpact(const SensorReadings& s, const RobotModel& model, bool exact) {
  // §3.5.1: time to the first contact of each landing limb; limbs already touching (the
  // supporting feet) are not impacts.
  // Standing, the limbs' velocities are finite differences of their positions (cheap, and enough
  // to keep the predictor's history warm); falling, their Jacobians give them exactly.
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
  prediction_ = predictor_.Update(s.t, gravity_, limbs);
  return prediction_.time_to_impact();
}

bool ImpactStage::HandLanded(int side) const {
  return measured_.count(side == 0 ? "left_hand" : "right_hand") > 0;
}

bool ImpactStage::HandAirborne(int side, const std::array<bool, 2>& has_landing) const {
  return has_landing[static_cast<size_t>(side)] && !HandLanded(side);
}

bool ImpactStage::HandsInTheAir(double t, const std::array<bool, 2>& has_landing) const {
  // Only hands with a landing to reach (a drop has none).
  if (t - impact_time_ > config_.reshape_after_impact_s) return false;
  return HandAirborne(0, has_landing) || HandAirborne(1, has_landing);
}

void ImpactStage::HoldAllButAirborneArms(const std::array<bool, 2>& has_landing,
                                         ServoReferences& refs) const {
  for (int j = 0; j < refs.q_ref.size(); ++j)
    if (const int arm = airborne_arm_joint_[static_cast<size_t>(j)];
        arm == 0 || !HandAirborne(arm - 1, has_landing)) {
      refs.q_ref(j) = refs.q_impact(j);
      refs.qd_ref(j) = 0;
    }
}

}  // namespace ukemi::fall
