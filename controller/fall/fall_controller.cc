#include "controller/fall/fall_controller.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>

#include "controller/fall/environment.h"
#include "controller/gains/adaptive_qp.h"
#include "controller/qp/qp_io.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Up to three of `points` spanning the largest triangle (a rigid body's contact patch: three
/// non-collinear points fix it; more would make the QP's contact rows dependent).
std::vector<Eigen::Vector3d> Representatives(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() <= 2) return points;
  size_t a = 0, b = 1;
  double best = -1;
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = i + 1; j < points.size(); ++j)
      if (const double d = (points[i] - points[j]).squaredNorm(); d > best) {
        best = d;
        a = i;
        b = j;
      }
  if (best < 1e-6) return {points[a]};  // All within 1 mm: one point.
  size_t c = a;
  double area = 0;
  for (size_t k = 0; k < points.size(); ++k)
    if (const double s = (points[b] - points[a]).cross(points[k] - points[a]).norm(); s > area) {
      area = s;
      c = k;
    }
  // Nearly collinear (a line contact, a foot on its edge): two points.
  if (area < 1e-3 * std::sqrt(best)) return {points[a], points[b]};
  return {points[a], points[b], points[c]};
}

/// The names `weight TASK W` and `stiffness TASK K` accept, and the FallWeights fields they set.
struct TaskFields {
  const char* name;
  double FallWeights::*weight;
  double FallWeights::*stiffness;  ///< Null: no stiffness.
};
constexpr TaskFields kTaskFields[] = {
    {"posture", &FallWeights::posture, &FallWeights::posture_stiffness},
    {"torso_orientation", &FallWeights::torso_orientation, &FallWeights::torso_stiffness},
    {"hand_position", &FallWeights::hand_position, &FallWeights::hand_stiffness},
    {"hands_distance", &FallWeights::hands_distance, &FallWeights::hands_distance_stiffness},
    {"knees_distance", &FallWeights::knees_distance, &FallWeights::knees_distance_stiffness},
    {"com", &FallWeights::com, &FallWeights::com_stiffness},
    {"arm_direction", &FallWeights::arm_direction, &FallWeights::arm_stiffness},
    // A hand reaching a raised top: its position's weight, its position's and arm's k_p.
    {"raised_hand_position", &FallWeights::raised_hand_position, &FallWeights::raised_stiffness},
    {"lambda", &FallWeights::lambda, nullptr},  // Not a task: the contact forces' regularization.
};

const TaskFields* FindTask(const std::string& name) {
  for (const TaskFields& t : kTaskFields)
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& FallTaskNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const TaskFields& t : kTaskFields) names.emplace_back(t.name);
    return names;
  }();
  return kNames;
}

bool SetFallWeight(FallWeights& w, const std::string& task, double value) {
  const TaskFields* t = FindTask(task);
  if (!t) return false;
  w.*(t->weight) = value;
  return true;
}

bool SetFallStiffness(FallWeights& w, const std::string& task, double value) {
  const TaskFields* t = FindTask(task);
  if (!t || !t->stiffness) return false;
  w.*(t->stiffness) = value;
  return true;
}

FallController::FallController(FallControllerConfig config, FallRobot robot,
                               std::vector<PlanarSurface> surfaces, const RobotModel& model)
    : config_(std::move(config)),
      robot_(std::move(robot)),
      surfaces_(std::move(surfaces)),
      predictor_(surfaces_),
      impact_cues_([] {
        // Force sensors and IMU. Not the encoders: the gain strategies zero a limb's gains
        // before its impact and its joints then swing (jvrc1_drop under adaptive: 6.8 rad/s
        // in one period, 0.2 s before the feet touch), which that cue takes for an impact.
        detection::ImpactCueSettings c;
        c.joint_velocity_jump = std::numeric_limits<double>::infinity();
        return c;
      }()),
      wbc_(LimitBands(model, false, false)),
      wbc_airborne_(LimitBands(model, false, true)),
      wbc_raised_(LimitBands(model, true, false)) {
  detector_ = detection::MakeDetector(config_.detector, config_.detector_threshold);
  if (!detector_)
    throw std::invalid_argument("FallController: unknown detector '" + config_.detector + "'");
  solver_ = qp::MakeQpSolver(config_.qp_backend);
  if (!solver_)
    throw std::invalid_argument("FallController: unknown QP backend '" + config_.qp_backend + "'");
  collisions_ = robot_.CollisionPairs();
  log_.series_names = {"time_to_impact_s", "fall_direction_x", "fall_direction_y", "qp_solve_ms",
                       "qp_ok"};
  InitCompliance(model);  // adaptive_mpc adds its series.
  airborne_arm_joint_.assign(model.joint_names().size(), 0);
  for (int side = 0; side < 2; ++side)
    for (const auto& j : robot_.arm_joints[side])
      airborne_arm_joint_[static_cast<size_t>(JointIndex(model, j))] = side + 1;
  safe_polygons_ = landing::SafePolygons(surfaces_, landing::kDefaultEdgeMargin);
  log_.qp_backend = solver_->name();

  // Arm workspaces (§3.2.1): wrist points over the arm joints' ranges, in the torso frame,
  // sampled once from the initial configuration (deterministic seed).
  const Eigen::VectorXd q0 = model.joint_q();
  const char* hands[2] = {"left_hand", "right_hand"};
  for (int side = 0; side < 2; ++side) {
    std::vector<int> idx;
    for (const auto& j : robot_.arm_joints[side]) idx.push_back(JointIndex(model, j));
    std::mt19937 rng(17 + side);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<Eigen::Vector3d> points;
    points.reserve(static_cast<size_t>(config_.workspace_samples));
    const Limb& hand = robot_.limb(hands[side]);
    for (int k = 0; k < config_.workspace_samples; ++k) {
      Eigen::VectorXd q = q0;
      for (int i : idx) {
        const double lo = std::isfinite(model.joint_lower()(i)) ? model.joint_lower()(i) : -M_PI;
        const double hi = std::isfinite(model.joint_upper()(i)) ? model.joint_upper()(i) : M_PI;
        q(i) = lo + (hi - lo) * unit(rng);
      }
      points.push_back(model.RelativePointPositionAt(q, hand.frame, hand.point, robot_.torso));
    }
    landing::WorkspaceResult w = landing::BuildArmWorkspace(points, robot_.torso_forward);
    if (!w.ok())
      log_.events.push_back({0, std::string("arm workspace (") + hands[side] + ") not built: " +
                                    w.message + "; the nearest-BIP rule is used"});
    workspace_[side] = std::move(w.workspace);
  }
}

FallController::~FallController() = default;

void FallController::SetPhase(Phase p) {
  phase_enum_ = p;
  static const char* kNames[] = {"standing", "falling", "impact", "rest"};
  phase_ = kNames[static_cast<int>(p)];
}

detection::FallSignals FallController::Signals(const SensorReadings& s) const {
  // The IMU's attitude, as on the real robot (§2.5: "the IMU threshold (z-axis > 15 deg)"); the
  // IMU frame's axes are the base's (x forward, z up).
  detection::FallSignals f;
  f.t = s.t;
  f.R_WTorso = s.imu_pose.R;
  f.up_Torso = Eigen::Vector3d::UnitZ();
  f.forward_Torso = Eigen::Vector3d::UnitX();
  f.p_WCom = s.com;
  f.v_WCom = s.com_velocity;
  f.specific_force_Imu = s.imu_specific_force;
  f.gravity_W = config_.gravity;
  for (const ContactSample& c : s.contacts)
    if (Loaded(c)) f.support_points_W.push_back(c.point_W);
  const int support = SupportSurface(surfaces_, s.com);
  if (support >= 0) {
    f.support_plane_point_W = surfaces_[static_cast<size_t>(support)].origin;
    f.support_plane_normal_W = surfaces_[static_cast<size_t>(support)].normal;
  }
  return f;
}

std::vector<wbc::SupportContact> FallController::SupportContacts(const SensorReadings& s,
                                                                 const RobotModel& model) const {
  std::vector<wbc::SupportContact> out;
  if (!s.contact_bodies) return out;
  std::vector<std::vector<Eigen::Vector3d>> points(s.contact_bodies->size());
  std::vector<Eigen::Vector3d> normals(s.contact_bodies->size(), Eigen::Vector3d::Zero());
  for (const ContactSample& c : s.contacts) {
    if (!Loaded(c) || c.contact_body < 0) continue;
    points[static_cast<size_t>(c.contact_body)].push_back(c.point_W);
    normals[static_cast<size_t>(c.contact_body)] += c.normal_W;
  }
  for (size_t b = 0; b < points.size(); ++b) {
    if (points[b].empty() || !model.HasFrame((*s.contact_bodies)[b])) continue;
    wbc::SupportContact sc;
    sc.frame = (*s.contact_bodies)[b];
    sc.points_W = Representatives(points[b]);
    sc.normal_W = normals[b].normalized();
    sc.friction = config_.friction;
    out.push_back(std::move(sc));
  }
  return out;
}

wbc::WbcSettings FallController::LimitBands(const RobotModel& model, bool trunk,
                                            bool airborne) const {
  wbc::WbcSettings s;
  s.dt = config_.period_s;
  s.lambda_weight = config_.weights.lambda;
  const int nj = model.num_joints();
  s.joint_limit_interaction = Eigen::VectorXd::Constant(nj, s.limit_interaction);
  s.joint_limit_safety = Eigen::VectorXd::Constant(nj, s.limit_safety);
  if (trunk)
    for (int j : gains::SelectImpactJoints(model, {robot_.torso})) {
      s.joint_limit_interaction(j) = config_.trunk_limit_interaction;
      s.joint_limit_safety(j) = config_.trunk_limit_safety;
    }
  if (airborne) {
    for (const auto& arm : robot_.arm_joints)
      for (const auto& joint : arm) {
        const int j = JointIndex(model, joint);
        s.joint_limit_interaction(j) = config_.airborne_limit_interaction;
        s.joint_limit_safety(j) = config_.airborne_limit_safety;
      }
  }
  return s;
}

std::vector<const tasks::Task*> FallController::FallTasks() const {
  return {posture_.get(),        com_.get(),     torso_.get(),
          hand_[0].get(),        hand_[1].get(), hands_distance_.get(),
          knees_distance_.get(), arm_[0].get(),  arm_[1].get()};
}

void FallController::SolveAndIntegrate(const SensorReadings& s, const RobotModel& model,
                                       const std::vector<const tasks::Task*>& tasks,
                                       ServoCommand& cmd, const wbc::WholeBodyQp* wbc) {
  const std::vector<wbc::SupportContact> contacts = SupportContacts(s, model);
  const wbc::WbcProblem p = (wbc ? *wbc : wbc_).Build(model, tasks, contacts, collisions_);
  const qp::QpResult r = solver_->Solve(p.qp);

  ++log_.qp_solves;
  log_.qp_solve_ms.push_back(r.solve_time_ms);
  last_solve_ms_ = r.solve_time_ms;
  if (!config_.qp_dump_dir.empty() && tick_ % 10 == 0)
    qp::DumpQpProblem(p.qp, config_.qp_dump_dir, "wbc", s.t);
  const bool finite = r.x.size() == p.qp.num_variables() && r.x.allFinite();
  if (!r.ok() || !finite) {
    // Keep the previous position command, at rest (never a NaN to a servo); count and log it.
    ++log_.qp_failures;
    qd_ref_.setZero();
    cmd.q_ref = q_ref_;
    cmd.qd_ref = qd_ref_;
    last_status_ = 0;
    if (log_.qp_failures <= 20)
      log_.events.push_back({s.t, std::string("qp ") + qp::ToString(r.status) + " (" +
                                      solver_->name() + "): previous command kept"});
    return;
  }
  last_status_ = 1;
  const Eigen::VectorXd qdd = wbc::WholeBodyQp::JointAccelerations(model, p, r.x);
  const double dt = config_.period_s;
  // The references integrate the QP's accelerations (docs/controller.md: the controller keeps
  // its own reference state; the servos' static error, which holds the robot against gravity,
  // stays in q_ref − q).
  qd_ref_ += qdd * dt;
  q_ref_ += qd_ref_ * dt;
  for (int j = 0; j < q_ref_.size(); ++j) {
    const double lo = model.joint_lower()(j) + 0.01, hi = model.joint_upper()(j) - 0.01;
    if (q_ref_(j) < lo || q_ref_(j) > hi) {
      q_ref_(j) = std::clamp(q_ref_(j), lo, hi);
      qd_ref_(j) = 0;
    }
  }
  cmd.q_ref = q_ref_;
  cmd.qd_ref = qd_ref_;
}

void FallController::Log(const SensorReadings& s) {
  log_.tick_t.push_back(s.t);
  const bool falling = phase_enum_ == Phase::kFalling;
  log_.values.push_back(falling ? last_time_to_impact_ : kNaN);
  log_.values.push_back(falling ? last_df_.x() : kNaN);
  log_.values.push_back(falling ? last_df_.y() : kNaN);
  log_.values.push_back(falling ? last_solve_ms_ : kNaN);
  log_.values.push_back(falling ? last_status_ : kNaN);
  LogPreview(s, log_.values);
}

void FallController::Tick(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) {
  const auto start = std::chrono::steady_clock::now();
  const bool was_falling = phase_enum_ == Phase::kFalling || phase_enum_ == Phase::kStanding;
  ++tick_;
  double cue_size = 0;
  const detection::ImpactCue cue = phase_enum_ == Phase::kStanding || phase_enum_ == Phase::kFalling
                                       ? UpdateImpactCues(s, &cue_size)
                                       : detection::ImpactCue::kNone;
  switch (phase_enum_) {
    case Phase::kStanding: {
      // The servos hold the initial posture; the detector watches, the impact predictor keeps
      // the limbs' velocity histories warm.
      PredictImpact(s, model);
      if (!detector_->Update(Signals(s))) break;
      StartFall(s, model, cmd);
      [[fallthrough]];
    }
    case Phase::kFalling: {
      if (cue != detection::ImpactCue::kNone) {
        impact_time_ = s.t;
        q_impact_ = q_ref_;
        MeasureSingularity(s, model);
        char what[96];
        std::snprintf(what, sizeof what, "impact (%s: %.4g %s)", detection::ToString(cue), cue_size,
                      cue == detection::ImpactCue::kContact ? "N"
                      : cue == detection::ImpactCue::kImu   ? "m/s^2 in one period"
                                                            : "rad/s in one period");
        log_.events.push_back({s.t, what});
        SetPhase(Phase::kImpact);
        qd_ref_.setZero();
        ComplyLanded(s, model, cmd);
        cmd.q_ref = q_ref_;
        cmd.qd_ref = qd_ref_;
        break;
      }
      const detection::FallDirection& dir = direction_.Update(Signals(s));
      Reshape(s, model, dir);
      last_time_to_impact_ = PredictImpact(s, model);
      SoftenBeforeImpact(s.t, cmd);
      SolveAndIntegrate(s, model, FallTasks(), cmd,
                        RaisedHand(0) || RaisedHand(1) ? &wbc_raised_ : &wbc_);
      break;
    }
    case Phase::kRest:
      Rest(s, model, cmd);
      break;
    case Phase::kImpact: {
      if (s.t - impact_time_ <= 0.3) MeasureSingularity(s, model);  // Limbs landing later.
      if (config_.gains != GainStrategy::kStiff) {
        // Limbs landing later get their gains changed before their own impact, and comply
        // from it on (§3.3.2: legs can comply while the arms still reshape).
        last_time_to_impact_ = PredictImpact(s, model);
        SoftenBeforeImpact(s.t, cmd);
        ComplyLanded(s, model, cmd);
      }
      if (HandsInTheAir(s.t)) {
        // The hands still in the air keep reshaping until they land (their shoulder angle is
        // what Fig. 2.4 / 2.6 are about, and the body keeps turning after the knees landed).
        // Only their arms move: every other joint keeps its reference from the impact (stiff).
        Reshape(s, model, direction_.Update(Signals(s)));
        SolveAndIntegrate(s, model, FallTasks(), cmd, &wbc_airborne_);
        for (int j = 0; j < q_ref_.size(); ++j)
          if (const int arm = airborne_arm_joint_[static_cast<size_t>(j)];
              arm == 0 || !HandAirborne(arm - 1)) {
            q_ref_(j) = q_impact_(j);
            qd_ref_(j) = 0;
          }
        cmd.q_ref = q_ref_;
        cmd.qd_ref = qd_ref_;
        break;
      }
      // Stiff: the references stay where the impact found them (Fig. 3.14's "Stiff").
      cmd.q_ref = q_ref_;
      cmd.qd_ref.setZero();
      if (s.com_velocity.norm() < config_.rest_speed) {
        if (slow_since_ < 0) slow_since_ = s.t;
        if (s.t - slow_since_ >= config_.rest_hold_s) SetPhase(Phase::kRest);
      } else {
        slow_since_ = -1;
      }
      break;
    }
  }
  // The time of the ticks that ran the fall pipeline (detection + direction + landing + QP).
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (was_falling && phase_enum_ == Phase::kFalling) log_.tick_ms.push_back(ms);
  log_.total_tick_ms += ms;
  Log(s);
}

void FallController::Finish(ControllerLog& log) {
  if (landing_valid_) {
    const landing::HandLanding* hl[2] = {&landing_.left, &landing_.right};
    const char* names[2] = {"left_hand", "right_hand"};
    for (int k = 0; k < 2; ++k) {
      if (!hl[k]->found) continue;
      ControllerLog::Landing l;
      l.limb = names[k];
      l.body = robot_.limb(names[k]).frame;
      l.surface = surfaces_[static_cast<size_t>(hl[k]->surface)].name;
      l.mpip = hl[k]->mpip;
      l.bip = hl[k]->bip;
      l.chosen_at_s = landing_time_[k];
      log_.landings.push_back(l);
    }
  }
  log = std::move(log_);
}

}  // namespace ukemi::fall
