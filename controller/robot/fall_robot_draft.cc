#include "controller/robot/fall_robot_draft.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/robot/kinematic_tree.h"

namespace ukemi::fall {

namespace {

constexpr int kLeft = 0, kRight = 1;
const char* const kSide[2] = {"left", "right"};

double Rounded(double x) { return std::abs(x) < 5e-4 ? 0.0 : std::round(x * 1000.0) / 1000.0; }

std::string Point(const Eigen::Vector3d& p) {
  return fmt::format("{:g} {:g} {:g}", Rounded(p.x()), Rounded(p.y()), Rounded(p.z()));
}

/// +1 or −1: the sign of dq at joint `b` that moves the world point `p` (on a body below `b`)
/// along `u`.
int SignMoving(const KinematicTree& tree, int b, const Eigen::Vector3d& p,
               const Eigen::Vector3d& u) {
  const Eigen::Vector3d v = tree.Axis(b).cross(p - tree.Origin(b));  // dp/dq
  return v.dot(u) >= 0 ? 1 : -1;
}

}  // namespace

FallRobotDraft DraftFallRobot(const RobotDescription& robot,
                              const std::map<std::string, double>& posture) {
  if (robot.bodies.empty()) throw std::runtime_error("the robot has no bodies");
  const KinematicTree tree(robot, posture);
  const int n = static_cast<int>(tree.size());
  FallRobotDraft d;

  // --- The feet: the bodies nearest the root that reach the lowest point, one each side. ---
  double ground = std::numeric_limits<double>::infinity();
  for (int b = 0; b < n; ++b) ground = std::min(ground, tree.Lowest(b));
  if (!std::isfinite(ground))
    throw std::runtime_error("the robot has no collision geometry: its feet cannot be found");
  int foot[2] = {-1, -1};
  const Eigen::Vector3d root_p = tree.Origin(0);
  for (int b = 0; b < n; ++b) {
    if (tree.Lowest(b) > ground + 0.01) continue;
    const int side = tree.Origin(b).y() > root_p.y() ? kLeft : kRight;
    if (foot[side] < 0 || tree.Depth(b) < tree.Depth(foot[side])) foot[side] = b;
  }
  if (foot[kLeft] < 0 || foot[kRight] < 0)
    throw std::runtime_error(fmt::format(
        "cannot find two feet: the bodies reaching the robot's lowest point (z = {:.3f} m in the "
        "posture) are all on its {} side",
        ground, foot[kLeft] < 0 ? "right" : "left"));
  const int pelvis = tree.CommonAncestor(foot[kLeft], foot[kRight]);
  if (pelvis == foot[kLeft] || pelvis == foot[kRight])
    throw std::runtime_error("the two feet are on one chain: " + tree.body(foot[kLeft]).name +
                             " and " + tree.body(foot[kRight]).name);
  d.pelvis = tree.body(pelvis).name;

  // --- The legs: knee, hip pitch, and their directions. ---
  for (int k = 0; k < 2; ++k) {
    const std::vector<int> leg = tree.Path(pelvis, foot[k]);
    const double hip_z = tree.Origin(leg.front()).z(), ankle_z = tree.Origin(foot[k]).z();
    int knee = -1, hip = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int b : leg) {
      if (!tree.Revolute(b) || std::abs(tree.Axis(b).y()) < 0.7) continue;
      const double off = std::abs(tree.Origin(b).z() - 0.5 * (hip_z + ankle_z));
      if (off < best) {
        best = off;
        knee = b;
      }
    }
    if (knee < 0)
      throw std::runtime_error(fmt::format("the {} leg ({} to {}) has no pitch joint for a knee",
                                           kSide[k], tree.body(leg.front()).name,
                                           tree.body(foot[k]).name));
    for (int b : leg) {
      if (b == knee) break;
      if (tree.Revolute(b) && std::abs(tree.Axis(b).y()) >= 0.7) hip = b;
    }
    if (hip < 0)
      throw std::runtime_error(fmt::format("the {} leg has no hip pitch joint above its knee {}",
                                           kSide[k], tree.body(knee).joint.name));
    d.knee[k] = tree.body(knee).joint.name;
    d.hip_pitch[k] = tree.body(hip).joint.name;
    d.knee_flexion[k] = SignMoving(tree, knee, tree.Origin(foot[k]), -Eigen::Vector3d::UnitX());
    d.hip_flexion[k] = SignMoving(tree, hip, tree.Origin(knee), Eigen::Vector3d::UnitX());

    // The knee lands on the front of the shank, at the height of the knee joint.
    DraftLimb knee_limb{std::string(kSide[k]) + "_knee", tree.body(knee).name, {}, {}, {}};
    Eigen::Vector3d front;
    if (!tree.Extreme(knee, Eigen::Vector3d::UnitX(), front, false))
      throw std::runtime_error(
          fmt::format("the {} shank {} has no collision geometry for the knee "
                      "to land on",
                      kSide[k], tree.body(knee).name));
    knee_limb.point = Eigen::Vector3d(front.x(), 0, 0);
    knee_limb.chain = {tree.body(knee).name, tree.body(hip).name};
    knee_limb.comply = {d.hip_pitch[k]};
    // The foot lands on its sole, below the ankle.
    DraftLimb foot_limb{std::string(kSide[k]) + "_foot", tree.body(foot[k]).name, {}, {}, {}};
    foot_limb.point = tree.X_WB(foot[k]).Inverse() *
                      Eigen::Vector3d(tree.Origin(foot[k]).x(), tree.Origin(foot[k]).y(), ground);
    foot_limb.chain = {tree.body(foot[k]).name, tree.body(knee).name, tree.body(hip).name};
    foot_limb.comply = {d.knee[k], d.hip_pitch[k]};
    d.limbs.push_back(knee_limb);
    d.limbs.push_back(foot_limb);
  }

  // --- The arms: each side's branch of the upper body. ---
  std::vector<int> side_leaves[2];
  const double half_stance =
      0.5 * std::abs(tree.Origin(foot[kLeft]).y() - tree.Origin(foot[kRight]).y());
  // The leaves outside the two legs (the subtrees of the pelvis's children toward the feet).
  const int leg_root[2] = {tree.Path(pelvis, foot[kLeft]).front(),
                           tree.Path(pelvis, foot[kRight]).front()};
  for (int b = 0; b < n; ++b) {
    if (!tree.children(b).empty() || tree.IsAncestor(leg_root[kLeft], b) ||
        tree.IsAncestor(leg_root[kRight], b))
      continue;
    const double y = tree.Origin(b).y() - root_p.y();
    if (y > 0.5 * half_stance) side_leaves[kLeft].push_back(b);
    if (y < -0.5 * half_stance) side_leaves[kRight].push_back(b);
  }
  int hand[2] = {-1, -1};
  for (int k = 0; k < 2; ++k) {
    if (side_leaves[k].empty())
      throw std::runtime_error(
          fmt::format("cannot find the {} arm: no branch of the upper body "
                      "ends on the robot's {} side",
                      kSide[k], kSide[k]));
    hand[k] = side_leaves[k].front();
    for (int b : side_leaves[k]) hand[k] = tree.CommonAncestor(hand[k], b);
  }
  const int torso = tree.CommonAncestor(hand[kLeft], hand[kRight]);
  d.torso = tree.body(torso).name;
  // The torso's own axes nearest the world's forward and up (a torso pitched in the posture
  // keeps its frame's axes).
  const auto nearest_axis = [&](const Eigen::Vector3d& w) {
    const Eigen::Vector3d in_torso = tree.X_WB(torso).R.transpose() * w;
    Eigen::Index i = 0;
    in_torso.cwiseAbs().maxCoeff(&i);
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    axis(i) = in_torso(i) > 0 ? 1 : -1;
    return axis;
  };
  d.torso_forward = nearest_axis(Eigen::Vector3d::UnitX());
  d.torso_up = nearest_axis(Eigen::Vector3d::UnitZ());
  for (int k = 0; k < 2; ++k) {
    const std::vector<int> arm = tree.Path(torso, hand[k]);
    if (arm.size() < 2)
      throw std::runtime_error(fmt::format("the {} arm ({}) has fewer than two bodies", kSide[k],
                                           tree.body(hand[k]).name));
    const int shoulder = arm.front();
    d.shoulder[k] = tree.body(shoulder).name;
    // The elbow: the joint across the arm nearest the middle of its length, measured to the
    // hand's tip (the farthest point of the hand's geometry from the shoulder): with no wrist
    // joint the hand is welded to the forearm, whose origin is the elbow.
    std::vector<double> s(arm.size(), 0.0);
    for (size_t i = 1; i < arm.size(); ++i)
      s[i] = s[i - 1] + (tree.Origin(arm[i]) - tree.Origin(arm[i - 1])).norm();
    double length = s.back();
    {
      Eigen::Vector3d u = tree.Origin(hand[k]) - tree.Origin(shoulder), tip;
      if (u.norm() > 1e-9 && tree.Extreme(hand[k], u.normalized(), tip))
        length +=
            std::max(0.0, (tree.X_WB(hand[k]) * tip - tree.Origin(hand[k])).dot(u.normalized()));
    }
    const Eigen::Vector3d along = (tree.Origin(hand[k]) - tree.Origin(shoulder)).normalized();
    int elbow = -1;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 1; i < arm.size(); ++i) {
      const int b = arm[i];
      if (!tree.Revolute(b) || std::abs(tree.Axis(b).dot(along)) > 0.5) continue;
      if (std::abs(s[i] - 0.5 * length) < best) {
        best = std::abs(s[i] - 0.5 * length);
        elbow = b;
      }
    }
    if (elbow < 0)
      throw std::runtime_error(
          fmt::format("the {} arm ({} to {}) has no joint across it for an "
                      "elbow",
                      kSide[k], d.shoulder[k], tree.body(hand[k]).name));
    // Fingers (and finger links welded by mimic joints) sit at the wrist: the hand is the body
    // nearest the elbow among those within 0.4 forearm of the branch's end, or the last of the
    // bodies at its point.
    {
      const double forearm = (tree.Origin(hand[k]) - tree.Origin(elbow)).norm();
      int h = hand[k];
      while (tree.body(h).parent != elbow && tree.body(h).parent >= 0 &&
             (tree.Origin(hand[k]) - tree.Origin(tree.body(h).parent)).norm() < 0.4 * forearm)
        h = tree.body(h).parent;
      // Of the bodies at that point (a wrist's joints meet), the one nearest the hand.
      for (int b : tree.Path(h, hand[k]))
        if ((tree.Origin(b) - tree.Origin(h)).norm() < 1e-3) h = b;
      if (h != hand[k])
        d.notes.push_back(fmt::format("{} hand: {} (the arm's branch ends at {}, at the wrist)",
                                      kSide[k], tree.body(h).name, tree.body(hand[k]).name));
      hand[k] = h;
    }
    d.elbow[k] = tree.body(elbow).joint.name;
    for (int b : arm) {
      if (tree.Movable(b)) d.arm_joints[k].push_back(tree.body(b).joint.name);
      if (b == elbow) break;
    }
    // Straight: the elbow's q that puts the wrist farthest from the shoulder, within its limits.
    // Flexion: from straight, the way that moves the hand forward (the upper arm as it is in the
    // posture: hanging, the forearm then swings to the front).
    const Eigen::Vector3d o = tree.Origin(elbow), a = tree.Axis(elbow);
    // The wrist: the hand's origin, or with no wrist joint (the hand welded to the forearm, its
    // origin the elbow's) the point of the hand's geometry farthest from the elbow.
    Eigen::Vector3d wrist = tree.Origin(hand[k]);
    if ((wrist - o).norm() < 0.01) {
      double farthest_tip = -1;
      for (int b = hand[k]; b < n; ++b) {
        if (!tree.IsAncestor(hand[k], b)) continue;
        for (const CollisionSphere& c : tree.body(b).collisions) {
          const Eigen::Vector3d p = tree.X_WB(b) * c.p_BS;
          if ((p - o).norm() + c.radius > farthest_tip) {
            farthest_tip = (p - o).norm() + c.radius;
            wrist = p;
          }
        }
      }
    }
    const JointDescription& ej = tree.body(elbow).joint;
    const auto q0_it = posture.find(ej.name);
    const double q0 = q0_it == posture.end() ? 0.0 : q0_it->second;
    const double lo = ej.has_limits ? ej.lower : -M_PI, hi = ej.has_limits ? ej.upper : M_PI;
    const auto wrist_at = [&](double q) {
      return Eigen::Vector3d(o + Eigen::AngleAxisd(q - q0, a) * (wrist - o));
    };
    double straight = lo, farthest = -1;
    for (int i = 0; i <= 720; ++i) {
      const double q = lo + (hi - lo) * i / 720.0;
      const double dist = (wrist_at(q) - tree.Origin(shoulder)).norm();
      if (dist > farthest + 1e-9) {
        farthest = dist;
        straight = q;
      }
    }
    if (std::abs(straight) < 0.05) straight = 0;
    const Eigen::Vector3d swing = a.cross(wrist_at(straight) - o);
    d.elbow_flexion[k] = swing.x() >= 0 ? 1 : -1;
    d.elbow_straight[k] = straight;
    const double room = d.elbow_flexion[k] > 0 ? hi - straight : straight - lo;
    d.notes.push_back(fmt::format(
        "{} elbow {}: straight at q = {:.3g} rad, flexes toward q {} (room {:.2f} rad to the "
        "limit)",
        kSide[k], d.elbow[k], straight, d.elbow_flexion[k] > 0 ? "+" : "-", room));
    if (room < M_PI / 2)
      d.notes.push_back(
          fmt::format("{} elbow {}: only {:.2f} rad of flexion before its limit "
                      "(Yoshikawa's optimum is pi/2)",
                      kSide[k], d.elbow[k], room));
    // The shoulder's pitch joint complies with the elbow when the hand lands.
    int shoulder_pitch = -1;
    for (int b : arm) {
      if (b == elbow) break;
      if (tree.Revolute(b) && std::abs(tree.Axis(b).y()) >= 0.7) {
        shoulder_pitch = b;
        break;
      }
    }
    DraftLimb hand_limb{std::string(kSide[k]) + "_hand", tree.body(hand[k]).name, {}, {}, {}};
    const Eigen::Vector3d out = (wrist - tree.Origin(elbow)).normalized();
    if (!tree.Extreme(hand[k], out, hand_limb.point))
      throw std::runtime_error(fmt::format(
          "the {} hand {} has no collision geometry to land on: add a <collision> to it (or to "
          "one of its fingers)",
          kSide[k], tree.body(hand[k]).name));
    // The joints from the hand toward the root: the wrist's (the hand's origin), the elbow,
    // the shoulder; with no wrist joint the hand is the elbow's body and the chain has two.
    hand_limb.chain = {tree.body(hand[k]).name};
    for (const std::string& c : {tree.body(elbow).name, d.shoulder[k]})
      if (c != hand_limb.chain.back()) hand_limb.chain.push_back(c);
    if (hand_limb.chain.size() < 3)
      d.notes.push_back(
          fmt::format("{} hand {}: no wrist joint, its chain is {} frames (the "
                      "forearm's and the upper arm's Def. 1 lines)",
                      kSide[k], tree.body(hand[k]).name, hand_limb.chain.size()));
    hand_limb.comply = {d.elbow[k]};
    if (shoulder_pitch >= 0) hand_limb.comply.push_back(tree.body(shoulder_pitch).joint.name);
    d.limbs.push_back(hand_limb);
  }
  // The limbs in the file's order.
  const std::vector<std::string> order = {"left_hand",  "right_hand", "left_knee",
                                          "right_knee", "left_foot",  "right_foot"};
  std::sort(d.limbs.begin(), d.limbs.end(), [&order](const DraftLimb& a, const DraftLimb& b) {
    return std::find(order.begin(), order.end(), a.name) <
           std::find(order.begin(), order.end(), b.name);
  });

  // --- The buttock: the pelvis's point lowest and farthest back. ---
  Eigen::Vector3d buttock;
  if (tree.Extreme(pelvis, Eigen::Vector3d(-1, 0, -1).normalized(), buttock, false)) {
    d.buttock = d.pelvis;
    // On the robot's mid-plane: the pelvis's spheres come in left-right pairs.
    const Pose& X_WP = tree.X_WB(pelvis);
    Eigen::Vector3d p_W = X_WP * buttock;
    p_W.y() = X_WP.p.y();
    d.buttock_point = X_WP.Inverse() * p_W;
  } else {
    d.notes.push_back("the pelvis " + d.pelvis +
                      " has no collision geometry: no buttock (back falls use the fixed "
                      "shoulder angle)");
  }
  return d;
}

std::string FallRobotText(const FallRobotDraft& d, const std::string& robot_name) {
  std::string t = fmt::format(
      "# fall_controller.txt for {}, drafted by `ukemi robot init` from the kinematic tree and\n"
      "# the collision geometry (docs/robots.md \"Drafting the robot file\"). Check each line.\n",
      robot_name);
  for (const std::string& note : d.notes) t += "# " + note + "\n";
  t += "torso " + d.torso + "\n";
  t += "torso_forward " + Point(d.torso_forward) + "\n";
  t += "torso_up " + Point(d.torso_up) + "\n";
  for (int k = 0; k < 2; ++k) t += fmt::format("shoulder {} {}\n", kSide[k], d.shoulder[k]);
  for (const DraftLimb& l : d.limbs) {
    t += "limb " + l.name + " " + l.frame + " " + Point(l.point) + " chain";
    for (const std::string& c : l.chain) t += " " + c;
    t += " comply";
    for (const std::string& c : l.comply) t += " " + c;
    t += "\n";
  }
  for (int k = 0; k < 2; ++k) {
    t += fmt::format("arm {}", kSide[k]);
    for (const std::string& j : d.arm_joints[k]) t += " " + j;
    t += "\n";
  }
  // The pre-impact posture (§2.3): knees bent, hips flexed, as the reference robots' files.
  for (int k = 0; k < 2; ++k)
    t += fmt::format("fall_posture {} {:g}\n", d.knee[k], 0.5 * d.knee_flexion[k]);
  for (int k = 0; k < 2; ++k)
    t += fmt::format("fall_posture {} {:g}\n", d.hip_pitch[k], 0.25 * d.hip_flexion[k]);
  for (int k = 0; k < 2; ++k) {
    t += fmt::format("elbow {} {} flexes {}", kSide[k], d.elbow[k],
                     d.elbow_flexion[k] > 0 ? "+" : "-");
    if (d.elbow_straight[k] != 0) t += fmt::format(" straight {:g}", Rounded(d.elbow_straight[k]));
    t += "\n";
  }
  if (!d.buttock.empty()) t += "buttock " + d.buttock + " " + Point(d.buttock_point) + "\n";
  for (const DraftCapsule& c : d.capsules)
    t += fmt::format("capsule {} {} {} {} {:g}\n", c.name, c.frame, Point(c.a), Point(c.b),
                     Rounded(c.radius));
  for (const auto& [a, b] : d.avoid) t += "avoid " + a + " " + b + "\n";
  return t;
}

}  // namespace ukemi::fall
