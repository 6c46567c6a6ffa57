// DraftCapsules (fall_robot_draft.h): self-collision capsules fitted to the bodies' collision
// spheres, and the pairs the reshaping QP keeps apart (docs/robots.md "Drafting the robot
// file"). No link or joint name is looked at: the bodies come from the draft's roles.
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "controller/geometry/segment.h"
#include "controller/robot/fall_robot_draft.h"
#include "engine/robot/kinematic_tree.h"

namespace ukemi::fall {

namespace {

constexpr double kApart = 0.02;  ///< [m] pairs closer than this standing are left out.

/// The capsule around the spheres (centre, radius) given in the body's frame: along the longest
/// side of their bounding box, as wide as its wider other side; false without spheres.
bool FitCapsule(const std::vector<std::pair<Eigen::Vector3d, double>>& spheres, DraftCapsule& c) {
  if (spheres.empty()) return false;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& [p, r] : spheres) {
    lo = lo.cwiseMin(p - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector3d::Constant(r));
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  Eigen::Index axis = 0;
  half.maxCoeff(&axis);
  double radius = 0;
  for (Eigen::Index i = 0; i < 3; ++i)
    if (i != axis) radius = std::max(radius, half(i));
  const double reach = std::max(0.0, half(axis) - radius);
  c.a = c.b = centre;
  c.a(axis) -= reach;
  c.b(axis) += reach;
  c.radius = radius;
  return true;
}

/// The closest distance between segments p0p1 and q0q1.
double SegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  double s = 0, t = 0;
  geometry::ClosestOnSegments(p0, p1, q0, q1, s, t);
  return ((p0 + s * (p1 - p0)) - (q0 + t * (q1 - q0))).norm();
}

}  // namespace

void DraftCapsules(const RobotDescription& robot, const std::map<std::string, double>& posture,
                   FallRobotDraft& d) {
  const KinematicTree tree(robot, posture);
  const int n = static_cast<int>(tree.size());
  const char* const side[2] = {"l_", "r_"};
  int hand[2] = {-1, -1};
  for (const DraftLimb& l : d.limbs) {
    if (l.name == "left_hand") hand[0] = robot.FindBody(l.frame);
    if (l.name == "right_hand") hand[1] = robot.FindBody(l.frame);
  }
  const int torso = robot.FindBody(d.torso);
  if (torso < 0 || hand[0] < 0 || hand[1] < 0) return;

  // The spheres of body b (with `subtree`, of its descendants too) in b's frame.
  const auto spheres = [&](int b, bool subtree) {
    std::vector<std::pair<Eigen::Vector3d, double>> out;
    const Pose X_BW = tree.X_WB(b).Inverse();
    for (int c = b; c < n; ++c) {
      if (c != b && !(subtree && tree.IsAncestor(b, c))) continue;
      for (const CollisionSphere& s : tree.body(c).collisions)
        out.emplace_back(X_BW * (tree.X_WB(c) * s.p_BS), s.radius);
    }
    return out;
  };
  // The head: of the torso's branches that hold neither hand, the body with geometry reaching
  // highest.
  int head = -1;
  double top = -std::numeric_limits<double>::infinity();
  for (int b = 0; b < n; ++b) {
    if (b == torso || !tree.IsAncestor(torso, b) || tree.IsAncestor(b, hand[0]) ||
        tree.IsAncestor(b, hand[1]))
      continue;
    Eigen::Vector3d p;
    if (!tree.Extreme(b, Eigen::Vector3d::UnitZ(), p, false)) continue;
    const double z = (tree.X_WB(b) * p).z();
    if (z > top) {
      top = z;
      head = b;
    }
  }

  struct Wanted {
    std::string name;
    int body;
    bool subtree;
  };
  std::vector<Wanted> wanted = {{"torso", torso, false}};
  if (head >= 0) wanted.push_back({"head", head, false});
  for (int k = 0; k < 2; ++k) {
    wanted.push_back({std::string(side[k]) + "thigh", robot.FindJoint(d.hip_pitch[k]), false});
    wanted.push_back({std::string(side[k]) + "forearm", robot.FindJoint(d.elbow[k]), false});
    wanted.push_back({std::string(side[k]) + "hand", hand[k], true});
  }
  std::map<std::string, DraftCapsule> made;
  for (const Wanted& w : wanted) {
    if (w.body < 0) continue;
    DraftCapsule c;
    c.name = w.name;
    c.frame = tree.body(w.body).name;
    if (!FitCapsule(spheres(w.body, w.subtree), c)) {
      d.notes.push_back(
          fmt::format("no capsule '{}': {} has no collision geometry", w.name, c.frame));
      continue;
    }
    made[w.name] = c;
    d.capsules.push_back(c);
  }
  // The pairs, kept only when apart standing.
  const auto world = [&](const DraftCapsule& c, const Eigen::Vector3d& p) {
    return Eigen::Vector3d(tree.X_WB(robot.FindBody(c.frame)) * p);
  };
  for (int k = 0; k < 2; ++k) {
    const std::string s = side[k];
    const std::pair<std::string, std::string> pairs[] = {
        {s + "forearm", "torso"},  {s + "hand", "torso"},        {s + "hand", "head"},
        {s + "hand", s + "thigh"}, {s + "forearm", s + "thigh"},
    };
    for (const auto& [a, b] : pairs) {
      const auto ia = made.find(a), ib = made.find(b);
      if (ia == made.end() || ib == made.end()) continue;
      const DraftCapsule &ca = ia->second, &cb = ib->second;
      const double gap =
          SegmentDistance(world(ca, ca.a), world(ca, ca.b), world(cb, cb.a), world(cb, cb.b)) -
          ca.radius - cb.radius;
      if (gap < kApart) {
        d.notes.push_back(
            fmt::format("not kept apart: capsules {} and {} are {:.3f} m apart "
                        "standing (less than {:g} m)",
                        a, b, gap, kApart));
        continue;
      }
      d.avoid.emplace_back(a, b);
    }
  }
}

}  // namespace ukemi::fall
