#include "engine/robot/kinematic_tree.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ukemi {

KinematicTree::KinematicTree(const RobotDescription& robot,
                             const std::map<std::string, double>& posture)
    : robot_(robot), X_WB_(robot.bodies.size()), children_(robot.bodies.size()) {
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    const BodyDescription& body = robot.bodies[b];
    const Pose X_WP = body.parent < 0 ? Pose{} : X_WB_[static_cast<size_t>(body.parent)];
    Pose motion;
    const auto q = posture.find(body.joint.name);
    const double qj = q == posture.end() ? 0.0 : q->second;
    if (body.joint.type == JointType::kRevolute || body.joint.type == JointType::kContinuous)
      motion.R = Eigen::AngleAxisd(qj, body.joint.axis.normalized()).toRotationMatrix();
    else if (body.joint.type == JointType::kPrismatic)
      motion.p = body.joint.axis.normalized() * qj;
    X_WB_[b] = X_WP * body.joint.X_PJ * motion;
    if (body.parent >= 0)
      children_[static_cast<size_t>(body.parent)].push_back(static_cast<int>(b));
  }
}

bool KinematicTree::Movable(int b) const {
  const JointType t = body(b).joint.type;
  return t == JointType::kRevolute || t == JointType::kContinuous || t == JointType::kPrismatic;
}

bool KinematicTree::Revolute(int b) const {
  const JointType t = body(b).joint.type;
  return t == JointType::kRevolute || t == JointType::kContinuous;
}

Eigen::Vector3d KinematicTree::Axis(int b) const {
  return X_WB(b).R * body(b).joint.axis.normalized();
}

int KinematicTree::Depth(int b) const {
  int d = 0;
  for (; body(b).parent >= 0; b = body(b).parent) ++d;
  return d;
}

bool KinematicTree::IsAncestor(int a, int b) const {
  for (; b >= 0; b = body(b).parent)
    if (a == b) return true;
  return false;
}

int KinematicTree::CommonAncestor(int a, int b) const {
  while (!IsAncestor(a, b)) a = body(a).parent;
  return a;
}

std::vector<int> KinematicTree::Path(int from, int to) const {
  std::vector<int> path;
  for (int b = to; b >= 0 && b != from; b = body(b).parent) path.push_back(b);
  std::reverse(path.begin(), path.end());
  return path;
}

double KinematicTree::Lowest(int b) const {
  double z = std::numeric_limits<double>::infinity();
  for (const CollisionSphere& s : body(b).collisions)
    z = std::min(z, (X_WB(b) * s.p_BS).z() - s.radius);
  return z;
}

bool KinematicTree::Extreme(int b, const Eigen::Vector3d& u, Eigen::Vector3d& p_B,
                            bool subtree) const {
  double best = -std::numeric_limits<double>::infinity();
  std::vector<int> todo = {b};
  while (!todo.empty()) {
    const int c = todo.back();
    todo.pop_back();
    for (const CollisionSphere& s : body(c).collisions) {
      const Eigen::Vector3d p = X_WB(c) * s.p_BS + s.radius * u;
      if (p.dot(u) > best) {
        best = p.dot(u);
        p_B = X_WB(b).Inverse() * p;
      }
    }
    if (subtree)
      for (int child : children(c)) todo.push_back(child);
  }
  return std::isfinite(best);
}

double KinematicTree::AxisInertia(int b, bool beyond) const {
  const Eigen::Vector3d o = Origin(b), a = Axis(b);
  double inertia = 0;
  for (int d = 0; d < static_cast<int>(size()); ++d) {
    if (IsAncestor(b, d) != beyond) continue;
    const BodyDescription& body = robot_.bodies[static_cast<size_t>(d)];
    if (!Revolute(b)) {
      inertia += body.mass;
      continue;
    }
    const Eigen::Matrix3d& R = X_WB_[static_cast<size_t>(d)].R;
    const Eigen::Vector3d r = X_WB_[static_cast<size_t>(d)] * body.com - o;
    inertia += a.dot(R * body.inertia * R.transpose() * a) + body.mass * a.cross(r).squaredNorm();
  }
  return inertia;
}

Eigen::Vector3d KinematicTree::CenterOfMass() const {
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double mass = 0;
  for (size_t b = 0; b < size(); ++b) {
    const BodyDescription& body = robot_.bodies[b];
    moment += body.mass * (X_WB_[b] * body.com);
    mass += body.mass;
  }
  return mass > 0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();
}

}  // namespace ukemi
