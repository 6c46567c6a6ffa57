// The reshaping stage (thesis §2.3, §3.2.1–3.2.2): the tasks built at detection, the fall type,
// the torso's vector orientation, the landing search and the hands' targets, the arms' shoulder
// angle and elbows (controller/reshaping).
#include "controller/fall/reshaping_stage.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "controller/fall/contacts.h"
#include "controller/fall/environment.h"
#include "controller/reshaping/arm_reshaping.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {
namespace {

/// h / kHrp4likeStandingHeight (ReshapingConfig), h the CoM's height above the middle of the feet
/// in `model`'s configuration, to the micrometre (hrp4like's scenes differ in its last bits, and
/// its factor is 1); 1 when h ≤ 0.
double LengthScale(const RobotModel& model, const FallRobot& robot, const Eigen::Vector3d& up) {
  const Limb &lf = robot.limb("left_foot"), &rf = robot.limb("right_foot");
  const Eigen::Vector3d feet =
      0.5 * (model.PointPosition(lf.frame, lf.point) + model.PointPosition(rf.frame, rf.point));
  const double h = (model.Com() - feet).dot(up);
  return h > 0 ? std::round(h * 1e6) / 1e6 / kHrp4likeStandingHeight : 1.0;
}

}  // namespace

ReshapingStage::ReshapingStage(ReshapingConfig config, const Eigen::Vector3d& gravity,
                               const FallRobot& robot, const std::vector<PlanarSurface>& surfaces,
                               const RobotModel& model, ControllerLog& log)
    : config_(std::move(config)), gravity_(gravity), robot_(robot), surfaces_(surfaces) {
  safe_polygons_ = landing::SafePolygons(surfaces_, landing::kDefaultEdgeMargin);
  scale_ = LengthScale(model, robot_, -gravity_.normalized());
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
      log.events.push_back({0, std::string("arm workspace (") + hands[side] +
                                   ") not built: " + w.message + "; the nearest-BIP rule is used"});
    workspace_[side] = std::move(w.workspace);
  }
}

void ReshapingStage::Start(const SensorReadings& s, const RobotModel& model,
                           const Eigen::VectorXd& q_ref) {
  // The posture at detection; the reshaping's offsets and the CoM lowering join once the fall
  // has a direction (Update): a vertical drop keeps its posture.
  const FallWeights& w = config_.weights;
  posture_ = std::make_unique<tasks::PostureTask>(model, q_ref);
  posture_->weight = w.posture;
  posture_->stiffness = w.posture_stiffness;
  const Eigen::Vector3d up = -gravity_.normalized();
  com_ = std::make_unique<tasks::ComTask>(s.com - config_.com_lowering * scale_ * up);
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
    hand_[k] = std::make_unique<tasks::PositionTask>(l.frame, l.point, InPlaneAxes(PlanarSurface{}),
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
  hands_distance_->stiffness = w.hands_distance_stiffness;
  const Limb &lk = robot_.limb("left_knee"), &rk = robot_.limb("right_knee");
  const int ground = SupportSurface(surfaces_, s.com);
  const Eigen::Vector3d g0 =
      ground >= 0 ? surfaces_[static_cast<size_t>(ground)].origin : Eigen::Vector3d::Zero();
  support_origin_ = g0;
  knees_distance_ = std::make_unique<tasks::RelativeDistanceTask>(
      tasks::RelativeDistanceTask::Side{lk.frame, lk.point, g0, Eigen::Vector3d::UnitZ()},
      tasks::RelativeDistanceTask::Side{rk.frame, rk.point, g0, Eigen::Vector3d::UnitZ()});
  knees_distance_->weight = 0;
  knees_distance_->stiffness = w.knees_distance_stiffness;
}

std::vector<const tasks::Task*> ReshapingStage::Tasks() const {
  return {posture_.get(),        com_.get(),     torso_.get(),
          hand_[0].get(),        hand_[1].get(), hands_distance_.get(),
          knees_distance_.get(), arm_[0].get(),  arm_[1].get()};
}

void ReshapingStage::Update(const SensorReadings& s, const RobotModel& model,
                            const detection::FallDirection& dir, const std::array<bool, 2>& landed,
                            ControllerLog& log) {
  if (dir.source == detection::FallDirectionSource::kNone) return;
  const FallWeights& w = config_.weights;
  const Eigen::Vector3d up = -gravity_.normalized();
  const Eigen::Vector3d df = dir.d_f_W;
  last_df_ = df;
  if (fall_type_.empty()) {
    // Front or back, chosen once (§2.3: side falls are turned toward the nearer of the two).
    front_ = !std::isfinite(dir.theta) || std::abs(dir.theta) <= M_PI / 2;
    const bool side = std::isfinite(dir.theta) && std::abs(dir.theta) > M_PI / 4 &&
                      std::abs(dir.theta) < 3 * M_PI / 4;
    fall_type_ = side ? (front_ ? "side (turned front)" : "side (turned back)")
                      : (front_ ? "front" : "back");
    log.fall_type = fall_type_;
    // The pre-impact posture: the posture at detection plus the robot file's offsets (knees
    // bent to lower the CoM, §2.3), inside the joint limits; the CoM height task with it.
    Eigen::VectorXd target = posture_->target();
    for (const auto& [joint, offset] : robot_.fall_posture) {
      const int j = JointIndex(model, joint);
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
  // §3.2.1 landing search with the current points. The stick turns about the body's contacts
  // ("a contact point (if any)"), not a landed arm's: pivoting on one hand, the other hand's
  // stick would be its own arm, and its MPIP jumps ahead in the tick before it lands.
  std::vector<Eigen::Vector3d> contact_points;
  for (const ContactSample& c : s.contacts)
    if (Loaded(c) && !OnArm(s, c)) contact_points.push_back(c.point_W);
  landing::LandingInput in;
  in.surfaces = surfaces_;
  in.safe_polygons = safe_polygons_;
  in.gravity = gravity_;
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
  landing::LandingResult found = landing::SearchLanding(in);
  // A hand that has landed keeps the landing it was reaching for (surface, MPIP, BIP), which
  // the report compares with where it touched: the search goes on, from the new contacts, only
  // for the hand still in the air (docs/controller.md, What the thesis leaves open).
  landing::HandLanding* result[2] = {&found.left, &found.right};
  const landing::HandLanding* previous[2] = {&landing_.left, &landing_.right};
  for (int k = 0; k < 2; ++k) {
    if (landing_valid_ && landed[static_cast<size_t>(k)]) {
      *result[k] = *previous[k];
    } else {
      landing_time_[k] = s.t;
    }
  }
  SeparateHands(found, in.left_shoulder - in.right_shoulder, landed);
  landing_ = std::move(found);
  landing_valid_ = true;
  const landing::HandLanding* hl[2] = {&landing_.left, &landing_.right};
  for (int k = 0; k < 2; ++k) {
    if (!hl[k]->found) {
      hand_[k]->weight = 0;
      arm_[k]->stiffness = w.arm_stiffness;
      continue;
    }
    const PlanarSurface& surf = surfaces_[static_cast<size_t>(hl[k]->surface)];
    hand_[k]->set_axes(InPlaneAxes(surf));  // x/y in the surface frame only (§3.2.2).
    hand_[k]->set_target(hl[k]->bip);
    // Reaching a raised top: the hand and its arm's direction converge faster (FallWeights).
    const bool reach = ReachesRaised(k);
    hand_[k]->weight = reach ? w.raised_hand_position : w.hand_position;
    hand_[k]->stiffness = reach ? w.raised_stiffness : w.hand_stiffness;
    arm_[k]->stiffness = reach ? w.raised_stiffness : w.arm_stiffness;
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

void ReshapingStage::ReshapeArms(const RobotModel& model, const Eigen::Vector3d& df_in) {
  // §2.3 arm reshaping, in the sagittal plane of the fall (controller/reshaping): the
  // shoulder-to-wrist direction at the shoulder angle δ (Fig. 2.4 front, Fig. 2.6 / Eq. 2.3
  // back) and the elbows' flexion (Yoshikawa, bounded in a back fall).
  const FallWeights& w = config_.weights;
  const Eigen::Vector3d up = -gravity_.normalized();
  Eigen::Vector3d df = df_in;
  if (fall_type_.rfind("side", 0) == 0) {
    // A side fall is being turned into a front or back one: the arms reason in the torso's
    // sagittal plane (its forward axis, or backward), where their pitch joints can comply.
    const Eigen::Vector3d f = model.FrameRotation(robot_.torso) * robot_.torso_forward;
    const Eigen::Vector3d fh = f - f.dot(up) * up;
    if (fh.norm() > 1e-6) df = (front_ ? 1.0 : -1.0) * fh.normalized();
  }
  const char* hands[2] = {"left_hand", "right_hand"};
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
    const bool on_ground =
        landing_valid_ && hl.found &&
        GroundLanding(n, hl.bip, support_origin_, up, config_.ground_landing_height * scale_);
    // §2.3 hands pulled up onto a raised surface: the arm aims at a point above the BIP, so the
    // hand comes down onto it (§3.2.2's BIP) rather than into the surface's edge.
    const bool raised = RaisedHand(k);
    Eigen::Vector3d aim = reshaping::ArmDirection(n, df, delta, gravity_);
    if (raised) {
      const Eigen::Vector3d v = hl.bip + config_.raised_aim_height * n - O;
      if (v.norm() > 1e-6) aim = v.normalized();
    } else if (landing_valid_ && hl.found && !on_ground) {
      // §3.2.2: the wrist goes onto its BIP, which the hand-position task asks for in the
      // surface's plane; the arm's direction turns sideways with it, or this task (weight 50
      // against the hand's 30) holds the hand in the shoulder's sagittal plane instead. A
      // ground BIP is on the shoulder's own circle (Fig. 3.2) unless the fall is sideways, where
      // the arms reason in the torso's plane (above): turning them there drove side_fall's
      // chest, hip and wrist into their stops (docs/controller.md, Arm reshaping).
      aim = reshaping::AimBeside(aim, hl.bip - O, up.cross(df), R);
    }
    arm_[k]->set_target(aim);
    arm_[k]->weight = w.arm_direction;
    if (robot_.elbow[k].empty()) continue;
    const int j = JointIndex(model, robot_.elbow[k]);
    const double lo = model.joint_lower()(j), hi = model.joint_upper()(j);
    // Flexion is measured from the straight arm (`straight Q`, 0 by default): the robot file's
    // `flexes` sign, else toward the limit farther from straight (a one-sided range).
    const double straight = robot_.elbow_straight[k];
    const double sign = robot_.elbow_flexes[k] != 0
                            ? robot_.elbow_flexes[k]
                            : (std::abs(lo - straight) > std::abs(hi - straight) ? -1.0 : 1.0);
    const double range = (sign > 0 ? hi - straight : straight - lo) - 0.05;
    double flexion = reshaping::ElbowFlexion(!front_, delta, config_.line_clearance,
                                             config_.min_elbow_flexion, range);
    // A front fall onto the ground ends with the arms carrying the upper body: the robot file
    // may ask for a straighter elbow than Yoshikawa's π/2 (hrp4like's 47 N·m elbows cannot hold
    // it at π/2 and are driven to their stops; docs/controller.md, Arm reshaping).
    if (raised) flexion = std::min(flexion, config_.raised_elbow_flexion);
    if (front_ && on_ground) flexion = std::min(flexion, robot_.ground_elbow_flexion[k]);
    posture_->set_target(j, straight + sign * flexion);
  }
}

void ReshapingStage::SeparateHands(landing::LandingResult& found,
                                   const Eigen::Vector3d& left_of_body,
                                   const std::array<bool, 2>& landed) const {
  // Two hands on one box or table: their BIPs apart across the body (config_.hands_apart); a
  // hand that has landed keeps its BIP, the other one moves.
  if (config_.hands_apart <= 0 || !found.left.found || !found.right.found ||
      found.left.surface != found.right.surface) {
    return;
  }
  const std::size_t i = static_cast<std::size_t>(found.left.surface);
  const PlanarSurface& surface = surfaces_[i];
  Eigen::Vector2d left = surface.ToPlane(found.left.bip), right = surface.ToPlane(found.right.bip);
  const Eigen::Vector2d lateral = surface.ToPlane(surface.origin + left_of_body);
  if (landing::SeparateHands(safe_polygons_[i], lateral, config_.hands_apart, left, right,
                             landed[0], landed[1])) {
    found.left.bip = surface.ToWorld(left);
    found.right.bip = surface.ToWorld(right);
  }
}

bool ReshapingStage::OnArm(const SensorReadings& s, const ContactSample& c) const {
  const std::string* body = ContactBody(s, c);
  if (!body) return false;
  for (const char* hand : {"left_hand", "right_hand"}) {
    const std::vector<std::string>& chain = robot_.limb(hand).chain;
    if (std::find(chain.begin(), chain.end(), *body) != chain.end()) return true;
  }
  return false;
}

bool ReshapingStage::OnRaisedTop(int side) const {
  const landing::HandLanding& hl = side == 0 ? landing_.left : landing_.right;
  if (!landing_valid_ || !hl.found) return false;
  const Eigen::Vector3d up = -gravity_.normalized();
  const Eigen::Vector3d& n = surfaces_[static_cast<size_t>(hl.surface)].normal;
  return FacesUp(n, up) &&
         !GroundLanding(n, hl.bip, support_origin_, up, config_.ground_landing_height * scale_);
}

bool ReshapingStage::RaisedHand(int side) const {
  return config_.raised_aim_height > 0 && front_ && OnRaisedTop(side);
}

bool ReshapingStage::ReachesRaised(int side) const {
  // A pulled-up hand keeps the default gains: its arm aims above the BIP, and a stiff aim holds
  // the hand up there while the forearms land on the edge (table, at k_p 150 or more).
  return OnRaisedTop(side) && !RaisedHand(side);
}

std::array<bool, 2> ReshapingStage::HasLanding() const {
  return {landing_valid_ && landing_.left.found, landing_valid_ && landing_.right.found};
}

void ReshapingStage::AppendLandings(ControllerLog& log) const {
  if (!landing_valid_) return;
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
    log.landings.push_back(l);
  }
}

}  // namespace ukemi::fall
