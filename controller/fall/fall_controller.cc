#include "controller/fall/fall_controller.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "controller/fall/environment.h"
#include "controller/qp/qp_io.h"
#include "controller/reshaping/arm_reshaping.h"
#include "controller/singularity/singularity.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {
namespace {

constexpr double kContactForce = 1.0;  // [N]: a contact that carries less is not counted.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::MatrixXd PlaneAxes(const PlanarSurface& s) {
  Eigen::MatrixXd axes(2, 3);
  axes << s.u.transpose(), s.v.transpose();
  return axes;
}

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

}  // namespace

const std::vector<std::string>& FallTaskNames() {
  static const std::vector<std::string> kNames = {
      "posture", "torso_orientation", "hand_position", "hands_distance", "knees_distance",
      "com",     "arm_direction",     "lambda"};
  return kNames;
}

bool SetFallWeight(FallWeights& w, const std::string& task, double value) {
  if (task == "posture")
    w.posture = value;
  else if (task == "torso_orientation")
    w.torso_orientation = value;
  else if (task == "hand_position")
    w.hand_position = value;
  else if (task == "hands_distance")
    w.hands_distance = value;
  else if (task == "knees_distance")
    w.knees_distance = value;
  else if (task == "com")
    w.com = value;
  else if (task == "arm_direction")
    w.arm_direction = value;
  else if (task == "lambda")
    w.lambda = value;
  else
    return false;
  return true;
}

FallController::FallController(FallControllerConfig config, FallRobot robot,
                               std::vector<PlanarSurface> surfaces, const RobotModel& model)
    : config_(std::move(config)),
      robot_(std::move(robot)),
      surfaces_(std::move(surfaces)),
      predictor_(surfaces_),
      wbc_([&] {
        wbc::WbcSettings s;
        s.dt = config_.period_s;
        s.lambda_weight = config_.weights.lambda;
        return s;
      }()) {
  detector_ = detection::MakeDetector(config_.detector, config_.detector_threshold);
  if (!detector_)
    throw std::invalid_argument("FallController: unknown detector '" + config_.detector + "'");
  solver_ = qp::MakeQpSolver(config_.qp_backend);
  if (!solver_)
    throw std::invalid_argument("FallController: unknown QP backend '" + config_.qp_backend + "'");
  collisions_ = robot_.CollisionPairs();
  InitCompliance(model);
  airborne_arm_joint_.assign(model.joint_names().size(), 0);
  for (int side = 0; side < 2; ++side)
    for (const auto& j : robot_.arm_joints[side]) {
      const auto& names = model.joint_names();
      airborne_arm_joint_[static_cast<size_t>(std::find(names.begin(), names.end(), j) -
                                              names.begin())] = side + 1;
    }
  safe_polygons_ = landing::SafePolygons(surfaces_, landing::kDefaultEdgeMargin);
  log_.qp_backend = solver_->name();
  log_.series_names = {"time_to_impact_s", "fall_direction_x", "fall_direction_y", "qp_solve_ms",
                       "qp_ok"};

  // Arm workspaces (§3.2.1): wrist points over the arm joints' ranges, in the torso frame,
  // sampled once from the initial configuration (deterministic seed).
  const std::vector<std::string>& names = model.joint_names();
  const Eigen::VectorXd q0 = model.joint_q();
  const char* hands[2] = {"left_hand", "right_hand"};
  for (int side = 0; side < 2; ++side) {
    std::vector<int> idx;
    for (const auto& j : robot_.arm_joints[side])
      idx.push_back(static_cast<int>(std::find(names.begin(), names.end(), j) - names.begin()));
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

void FallController::StartFall(const SensorReadings& s, const RobotModel& model,
                               const ServoCommand& cmd) {
  SetPhase(Phase::kFalling);
  detection_time_ = s.t;
  q_ref_ = cmd.q_ref;
  qd_ref_ = Eigen::VectorXd::Zero(cmd.q_ref.size());
  K0_ = cmd.K;
  B0_ = cmd.B;
  support_at_detection_.assign(s.contact_bodies ? s.contact_bodies->size() : 0, false);
  for (const ContactSample& c : s.contacts)
    if (Loaded(c) && c.contact_body >= 0)
      support_at_detection_[static_cast<size_t>(c.contact_body)] = true;
  direction_.Start(Signals(s));
  log_.events.push_back({s.t, "fall detected: " + detector_->reason()});

  // The posture at detection; the reshaping's offsets and the CoM lowering join once the fall
  // has a direction (Reshape): a vertical drop keeps its posture.
  const FallWeights& w = config_.weights;
  posture_ = std::make_unique<tasks::PostureTask>(model, cmd.q_ref);
  posture_->weight = w.posture;
  posture_->stiffness = w.posture_stiffness;
  const Eigen::Vector3d up = -config_.gravity.normalized();
  com_ = std::make_unique<tasks::ComTask>(s.com - config_.com_lowering * up);
  com_->weight = 0;
  com_->stiffness = w.com_stiffness;
  com_->dim_weight = Eigen::Vector3d(0, 0, 1);  // Height only: the fall itself is not resisted.
  const Eigen::Vector3d lateral = robot_.torso_up.cross(robot_.torso_forward);
  torso_ = std::make_unique<tasks::VectorOrientationTask>(
      robot_.torso, lateral, model.FrameRotation(robot_.torso) * lateral);
  torso_->weight = 0;  // Until d^f is known.
  torso_->stiffness = w.torso_stiffness;
  const char* hands[2] = {"left_hand", "right_hand"};
  for (int k = 0; k < 2; ++k) {
    const Limb& l = robot_.limb(hands[k]);
    hand_[k] = std::make_unique<tasks::PositionTask>(l.frame, l.point, PlaneAxes(PlanarSurface{}),
                                                     model.PointPosition(l.frame, l.point));
    hand_[k]->weight = 0;
    hand_[k]->stiffness = w.hand_stiffness;
  }
  for (int k = 0; k < 2; ++k) {
    const Limb& l = robot_.limb(hands[k]);
    arm_[k] = std::make_unique<tasks::DirectionTask>(robot_.shoulder[k], Eigen::Vector3d::Zero(),
                                                     l.frame, l.point, -up);
    arm_[k]->weight = 0;
    arm_[k]->stiffness = w.arm_stiffness;
  }
  const Limb &lh = robot_.limb("left_hand"), &rh = robot_.limb("right_hand");
  hands_distance_ = std::make_unique<tasks::RelativeDistanceTask>(
      tasks::RelativeDistanceTask::Side{lh.frame, lh.point, {}, Eigen::Vector3d::UnitZ()},
      tasks::RelativeDistanceTask::Side{rh.frame, rh.point, {}, Eigen::Vector3d::UnitZ()});
  hands_distance_->weight = 0;
  hands_distance_->stiffness = w.distance_stiffness;
  const Limb &lk = robot_.limb("left_knee"), &rk = robot_.limb("right_knee");
  const int ground = SupportSurface(surfaces_, s.com);
  const Eigen::Vector3d g0 =
      ground >= 0 ? surfaces_[static_cast<size_t>(ground)].origin : Eigen::Vector3d::Zero();
  knees_distance_ = std::make_unique<tasks::RelativeDistanceTask>(
      tasks::RelativeDistanceTask::Side{lk.frame, lk.point, g0, Eigen::Vector3d::UnitZ()},
      tasks::RelativeDistanceTask::Side{rk.frame, rk.point, g0, Eigen::Vector3d::UnitZ()});
  knees_distance_->weight = 0;
  knees_distance_->stiffness = w.distance_stiffness;
}

void FallController::Reshape(const SensorReadings& s, const RobotModel& model,
                             const detection::FallDirection& dir) {
  if (dir.source == detection::FallDirectionSource::kNone) return;
  const FallWeights& w = config_.weights;
  const Eigen::Vector3d up = -config_.gravity.normalized();
  const Eigen::Vector3d df = dir.d_f_W;
  last_df_ = df;
  if (log_.fall_type.empty()) {
    // Front or back, chosen once (§2.3: side falls are turned toward the nearer of the two).
    front_ = !std::isfinite(dir.theta) || std::abs(dir.theta) <= M_PI / 2;
    const bool side = std::isfinite(dir.theta) && std::abs(dir.theta) > M_PI / 4 &&
                      std::abs(dir.theta) < 3 * M_PI / 4;
    log_.fall_type = side ? (front_ ? "side (turned front)" : "side (turned back)")
                          : (front_ ? "front" : "back");
    // The pre-impact posture: the posture at detection plus the robot file's offsets (knees
    // bent to lower the CoM, §2.3), inside the joint limits; the CoM height task with it.
    const std::vector<std::string>& names = model.joint_names();
    Eigen::VectorXd target = posture_->target();
    for (const auto& [joint, offset] : robot_.fall_posture) {
      const int j = static_cast<int>(std::find(names.begin(), names.end(), joint) - names.begin());
      target(j) = std::clamp(target(j) + offset, model.joint_lower()(j) + 0.05,
                             model.joint_upper()(j) - 0.05);
    }
    posture_->set_target(target);
    com_->weight = w.com;
  }
  // §3.2.2 vector orientation: the torso's lateral axis horizontal and orthogonal to d^f
  // (u* ∈ D_0, u*·d^f = 0), its sign facing the fall (front) or opposing it (back).
  const Eigen::Vector3d target = (front_ ? 1.0 : -1.0) * up.cross(df).normalized();
  torso_->set_target(target);
  torso_->weight = w.torso_orientation;
  knees_distance_->weight = front_ ? w.knees_distance : 0;
  ReshapeArms(model, df);

  if (!config_.landing_search) return;
  // §3.2.1 landing search with the current points.
  std::vector<Eigen::Vector3d> contact_points;
  for (const ContactSample& c : s.contacts)
    if (Loaded(c)) contact_points.push_back(c.point_W);
  landing::LandingInput in;
  in.surfaces = surfaces_;
  in.safe_polygons = safe_polygons_;
  in.gravity = config_.gravity;
  if (!contact_points.empty()) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (const auto& c : contact_points) p += c;
    in.pivot = p / static_cast<double>(contact_points.size());
  } else {
    const Limb &lf = robot_.limb("left_foot"), &rf = robot_.limb("right_foot");
    const int ground = SupportSurface(surfaces_, s.com);
    PlanarSurface plane = ground >= 0 ? surfaces_[static_cast<size_t>(ground)] : PlanarSurface{};
    in.pivot = landing::FeetPivot(model.PointPosition(lf.frame, lf.point),
                                  model.PointPosition(rf.frame, rf.point), plane);
  }
  in.left_shoulder = model.PointPosition(robot_.shoulder[0], Eigen::Vector3d::Zero());
  in.right_shoulder = model.PointPosition(robot_.shoulder[1], Eigen::Vector3d::Zero());
  in.fall_direction = df;
  in.R_W_torso = model.FrameRotation(robot_.torso);
  in.side = front_ ? landing::FallSide::kFront : landing::FallSide::kBack;
  in.workspace = &workspace_[0];
  in.right_workspace = &workspace_[1];
  landing_ = landing::SearchLanding(in);
  landing_valid_ = true;
  landing_time_ = s.t;
  const landing::HandLanding* hl[2] = {&landing_.left, &landing_.right};
  for (int k = 0; k < 2; ++k) {
    if (!hl[k]->found) {
      hand_[k]->weight = 0;
      continue;
    }
    const PlanarSurface& surf = surfaces_[static_cast<size_t>(hl[k]->surface)];
    hand_[k]->set_axes(PlaneAxes(surf));  // x/y in the surface frame only (§3.2.2).
    hand_[k]->set_target(hl[k]->bip);
    hand_[k]->weight = w.hand_position;
  }
  if (hl[0]->found && hl[1]->found) {
    // §3.2.2 relative distance: both wrists reach their surfaces together (Eq. 3.5–3.8).
    auto& a = hands_distance_->first();
    auto& b = hands_distance_->second();
    a.surface_point = hl[0]->bip;
    a.surface_normal = surfaces_[static_cast<size_t>(hl[0]->surface)].normal;
    b.surface_point = hl[1]->bip;
    b.surface_normal = surfaces_[static_cast<size_t>(hl[1]->surface)].normal;
    hands_distance_->weight = w.hands_distance;
  } else {
    hands_distance_->weight = 0;
  }
}

void FallController::ReshapeArms(const RobotModel& model, const Eigen::Vector3d& df_in) {
  // §2.3 arm reshaping, in the sagittal plane of the fall (controller/reshaping): the
  // shoulder-to-wrist direction at the shoulder angle δ (Fig. 2.4 front, Fig. 2.6 / Eq. 2.3
  // back) and the elbows' flexion (Yoshikawa, bounded in a back fall).
  const FallWeights& w = config_.weights;
  const Eigen::Vector3d up = -config_.gravity.normalized();
  Eigen::Vector3d df = df_in;
  if (log_.fall_type.rfind("side", 0) == 0) {
    // A side fall is being turned into a front or back one: the arms reason in the torso's
    // sagittal plane (its forward axis, or backward), where their pitch joints can comply.
    const Eigen::Vector3d f = model.FrameRotation(robot_.torso) * robot_.torso_forward;
    const Eigen::Vector3d fh = f - f.dot(up) * up;
    if (fh.norm() > 1e-6) df = (front_ ? 1.0 : -1.0) * fh.normalized();
  }
  const char* hands[2] = {"left_hand", "right_hand"};
  const std::vector<std::string>& names = model.joint_names();
  for (int k = 0; k < 2; ++k) {
    const landing::HandLanding& hl = k == 0 ? landing_.left : landing_.right;
    const Eigen::Vector3d n =
        landing_valid_ && hl.found ? surfaces_[static_cast<size_t>(hl.surface)].normal : up;
    const Limb& hand = robot_.limb(hands[k]);
    const Eigen::Vector3d O = model.PointPosition(robot_.shoulder[k], Eigen::Vector3d::Zero());
    const double R = (model.PointPosition(hand.frame, hand.point) - O).norm();
    double delta = config_.front_shoulder_angle;
    if (!front_) {
      delta = config_.back_shoulder_min;
      if (!robot_.buttock_frame.empty()) {
        const reshaping::BackFallShoulder b = reshaping::SolveBackFallShoulder(
            O, R, model.PointPosition(robot_.buttock_frame, robot_.buttock_point), n, df,
            config_.buttock_offset);
        // δ⁺: the hands lead the fall, beyond the shoulders (Fig. 2.6), within the shoulder's
        // backward range (the ad hoc bound back_shoulder_max).
        if (b.reachable) delta = b.delta_plus;
      }
      delta = std::clamp(delta, config_.back_shoulder_min, config_.back_shoulder_max);
    }
    arm_[k]->set_target(reshaping::ArmDirection(n, df, delta, config_.gravity));
    arm_[k]->weight = w.arm_direction;
    if (robot_.elbow[k].empty()) continue;
    const int j =
        static_cast<int>(std::find(names.begin(), names.end(), robot_.elbow[k]) - names.begin());
    const double lo = model.joint_lower()(j), hi = model.joint_upper()(j);
    // Flexion is toward the limit farther from 0 (the elbow's range is one-sided).
    const double sign = std::abs(lo) > std::abs(hi) ? -1.0 : 1.0;
    const double range = std::max(std::abs(lo), std::abs(hi)) - 0.05;
    const double flexion = reshaping::ElbowFlexion(!front_, delta, config_.line_clearance,
                                                   config_.min_elbow_flexion, range);
    posture_->set_target(j, sign * flexion);
  }
}

bool FallController::HandsInTheAir(double t) const {
  // Only hands with a landing to reach (a drop has none).
  if (t - impact_time_ > config_.reshape_after_impact_s || !landing_valid_) return false;
  return HandAirborne(0) || HandAirborne(1);
}

bool FallController::HandAirborne(int side) const {
  const landing::HandLanding& hl = side == 0 ? landing_.left : landing_.right;
  return landing_valid_ && hl.found && !measured_.count(side == 0 ? "left_hand" : "right_hand");
}

void FallController::SolveAndIntegrate(const SensorReadings& s, const RobotModel& model,
                                       ServoCommand& cmd) {
  std::vector<const tasks::Task*> active = {
      posture_.get(),        com_.get(),     torso_.get(),
      hand_[0].get(),        hand_[1].get(), hands_distance_.get(),
      knees_distance_.get(), arm_[0].get(),  arm_[1].get()};
  const std::vector<wbc::SupportContact> contacts = SupportContacts(s, model);
  const wbc::WbcProblem p = wbc_.Build(model, active, contacts, collisions_);
  const qp::QpResult r = solver_->Solve(p.qp);

  ++log_.qp_solves;
  log_.qp_solve_ms.push_back(r.solve_time_ms);
  last_solve_ms_ = r.solve_time_ms;
  if (!config_.qp_dump_dir.empty() && tick_ % 10 == 0) {
    std::error_code ec;
    std::filesystem::create_directories(config_.qp_dump_dir, ec);
    char name[64];
    std::snprintf(name, sizeof name, "/wbc_%07.3f.qp", s.t);
    std::string error;
    qp::WriteQpProblem(p.qp, config_.qp_dump_dir + name, &error);
  }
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

bool FallController::ImpactDetected(const SensorReadings& s) const {
  return std::any_of(s.contacts.begin(), s.contacts.end(),
                     [this](const ContactSample& c) { return IsImpact(c); });
}

const Limb* FallController::NearestLimb(const RobotModel& model, const Eigen::Vector3d& p_W) const {
  const Limb* nearest = nullptr;
  double best = 0.15;
  for (const auto& [name, limb] : robot_.limbs) {
    const double d = (model.PointPosition(limb.frame, limb.point) - p_W).norm();
    if (d < best) {
      best = d;
      nearest = &limb;
    }
  }
  return nearest;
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
    const Limb* nearest = NearestLimb(model, c.point_W);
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
    const auto& names = model.joint_names();
    for (const auto& j : loop_motors)
      motors.push_back(model.joint_velocity_offset() +
                       static_cast<int>(std::find(names.begin(), names.end(), j) - names.begin()));
    const singularity::LoopSingularity loop =
        singularity::ClosedLoopSingularityAngle(jacobians, forces, motors);
    if (loop.valid) {
      min_angle = std::min(min_angle, loop.angle_deg);
      const int off = model.joint_velocity_offset();
      const std::string motor =
          loop.argmin >= off ? names[static_cast<size_t>(loop.argmin - off)] : "?";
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

void FallController::Log(const SensorReadings& s) {
  log_.tick_t.push_back(s.t);
  const bool falling = phase_enum_ == Phase::kFalling;
  log_.values.push_back(falling ? last_time_to_impact_ : kNaN);
  log_.values.push_back(falling ? last_df_.x() : kNaN);
  log_.values.push_back(falling ? last_df_.y() : kNaN);
  log_.values.push_back(falling ? last_solve_ms_ : kNaN);
  log_.values.push_back(falling ? last_status_ : kNaN);
}

void FallController::Tick(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) {
  const auto start = std::chrono::steady_clock::now();
  const bool was_falling = phase_enum_ == Phase::kFalling || phase_enum_ == Phase::kStanding;
  ++tick_;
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
      if (ImpactDetected(s)) {
        impact_time_ = s.t;
        q_impact_ = q_ref_;
        MeasureSingularity(s, model);
        log_.events.push_back({s.t, "impact"});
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
      SolveAndIntegrate(s, model, cmd);
      break;
    }
    case Phase::kImpact:
    case Phase::kRest: {
      if (s.t - impact_time_ <= 0.3) MeasureSingularity(s, model);  // Limbs landing later.
      if (config_.gains != GainStrategy::kStiff && phase_enum_ == Phase::kImpact) {
        // Limbs landing later get their gains changed before their own impact, and comply
        // from it on (§3.3.2: legs can comply while the arms still reshape).
        last_time_to_impact_ = PredictImpact(s, model);
        SoftenBeforeImpact(s.t, cmd);
        ComplyLanded(s, model, cmd);
      }
      if (phase_enum_ == Phase::kRest) RampBack(s.t, model, cmd);
      if (phase_enum_ == Phase::kImpact && HandsInTheAir(s.t)) {
        // The hands still in the air keep reshaping until they land (their shoulder angle is
        // what Fig. 2.4 / 2.6 are about, and the body keeps turning after the knees landed).
        // Only their arms move: every other joint keeps its reference from the impact (stiff).
        Reshape(s, model, direction_.Update(Signals(s)));
        SolveAndIntegrate(s, model, cmd);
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
      if (phase_enum_ == Phase::kImpact) {
        if (s.com_velocity.norm() < config_.rest_speed) {
          if (slow_since_ < 0) slow_since_ = s.t;
          if (s.t - slow_since_ >= config_.rest_hold_s) SetPhase(Phase::kRest);
        } else {
          slow_since_ = -1;
        }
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
      l.chosen_at_s = landing_time_;
      log_.landings.push_back(l);
    }
  }
  log = std::move(log_);
}

}  // namespace ukemi::fall
