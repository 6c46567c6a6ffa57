#include "controller/robot/standing_posture.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "engine/robot/kinematic_tree.h"

namespace ukemi::fall {

namespace {

const char* const kSide[2] = {"left", "right"};

/// The sole of `foot` from its collision spheres at the start posture: the spheres' lowest
/// points along the sole normal, those within a quarter of the foot's extent along it from the
/// lowest, fitted by a plane (refined twice). Returns the plane's normal (out of the sole) and
/// the centre of the selected points' extent in the plane, both in the foot's frame.
void FindSole(const KinematicTree& tree, int foot, Eigen::Vector3d& center, Eigen::Vector3d& n) {
  const BodyDescription& body = tree.body(foot);
  if (body.collisions.empty())
    throw std::runtime_error(
        fmt::format("the foot {} has no collision geometry: its sole cannot "
                    "be found",
                    body.name));
  n = tree.X_WB(foot).R.transpose() * -Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3d> sole;
  for (int pass = 0; pass < 3; ++pass) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const CollisionSphere& s : body.collisions) {
      const double d = s.p_BS.dot(n) + s.radius;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    sole.clear();
    for (const CollisionSphere& s : body.collisions)
      if (s.p_BS.dot(n) + s.radius >= hi - 0.25 * (hi - lo)) sole.push_back(s.p_BS + s.radius * n);
    if (sole.size() < 3) break;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : sole) mean += p;
    mean /= static_cast<double>(sole.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : sole) scatter += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
    // Collinear points (a single row of spheres) leave the plane undecided: keep the normal.
    if (eig.eigenvalues()(1) < 1e-6 * eig.eigenvalues()(2)) break;
    Eigen::Vector3d normal = eig.eigenvectors().col(0);
    if (normal.dot(n) < 0) normal = -normal;
    n = normal.normalized();
  }
  // The centre of the points' extent along two axes of the plane (the foot's forward axis at the
  // start, projected, and the one across it).
  Eigen::Vector3d fwd = tree.X_WB(foot).R.transpose() * Eigen::Vector3d::UnitX();
  fwd = (fwd - fwd.dot(n) * n).normalized();
  const Eigen::Vector3d side = n.cross(fwd);
  double a0 = std::numeric_limits<double>::infinity(), a1 = -a0, b0 = a0, b1 = -a0, c = -a0;
  for (const Eigen::Vector3d& p : sole) {
    a0 = std::min(a0, p.dot(fwd));
    a1 = std::max(a1, p.dot(fwd));
    b0 = std::min(b0, p.dot(side));
    b1 = std::max(b1, p.dot(side));
    c = std::max(c, p.dot(n));
  }
  center = 0.5 * (a0 + a1) * fwd + 0.5 * (b0 + b1) * side + c * n;
}

Eigen::Vector3d RotationError(const Eigen::Matrix3d& target, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(target * R.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace

StandingPosture SolveStandingPosture(const RobotDescription& robot,
                                     const std::map<std::string, double>& start,
                                     const FallRobotDraft& roles,
                                     const StandingPostureOptions& opt) {
  StandingPosture out;
  std::map<std::string, double> q = start;
  for (const std::string& j : robot.JointNames()) q.emplace(j, 0.0);
  int foot[2] = {-1, -1};
  for (const DraftLimb& l : roles.limbs)
    for (int k = 0; k < 2; ++k)
      if (l.name == std::string(kSide[k]) + "_foot") foot[k] = robot.FindBody(l.frame);
  const int pelvis = robot.FindBody(roles.pelvis);
  if (foot[0] < 0 || foot[1] < 0 || pelvis < 0)
    throw std::runtime_error("the roles name no pelvis or no left_foot / right_foot limb");
  // Every joint within its margins: a published robot's q = 0 is often on a stop (a shoulder
  // roll or an elbow whose range ends at 0), where the servo would hold it against the stop.
  // The legs' joints are solved (and kept within the margins) below: their start stays, as
  // the soles are found from it.
  std::set<std::string> legs;
  for (int k = 0; k < 2; ++k)
    for (int b = foot[k]; b >= 0 && b != pelvis; b = robot.bodies[static_cast<size_t>(b)].parent)
      legs.insert(robot.bodies[static_cast<size_t>(b)].joint.name);
  for (const BodyDescription& b : robot.bodies) {
    const JointDescription& j = b.joint;
    if (legs.count(j.name)) continue;
    const auto it = q.find(j.name);
    if (!j.has_limits || it == q.end()) continue;
    const double m = opt.limit_margin * (j.upper - j.lower);
    const double inside = std::clamp(it->second, j.lower + m, j.upper - m);
    if (inside == it->second) continue;
    out.notes.push_back(
        fmt::format("{} = {:.4g} rad: its start {:.4g} is within {:g} % of the "
                    "range of a limit ([{:.4g}, {:.4g}])",
                    j.name, inside, it->second, 100 * opt.limit_margin, j.lower, j.upper));
    it->second = inside;
  }
  const KinematicTree tree0(robot, q);

  // The variables: the legs' movable joints, pelvis to foot.
  std::vector<int> vars;  // body indices
  std::vector<double> lo, hi;
  int knee[2], hip[2];
  double length[2];
  for (int k = 0; k < 2; ++k) {
    knee[k] = robot.FindJoint(roles.knee[k]);
    hip[k] = robot.FindJoint(roles.hip_pitch[k]);
    if (knee[k] < 0 || hip[k] < 0)
      throw std::runtime_error(
          fmt::format("the {} leg's knee or hip pitch joint is not a movable "
                      "joint of the robot",
                      kSide[k]));
    for (int b : tree0.Path(pelvis, foot[k])) {
      if (!tree0.Movable(b)) continue;
      const JointDescription& j = tree0.body(b).joint;
      double l = -M_PI, h = M_PI;
      if (j.has_limits) {
        const double m = opt.limit_margin * (j.upper - j.lower);
        l = j.lower + m;
        h = j.upper - m;
      }
      vars.push_back(b);
      lo.push_back(l);
      hi.push_back(h);
    }
    length[k] = (tree0.Origin(knee[k]) - tree0.Origin(hip[k])).norm() +
                (tree0.Origin(foot[k]) - tree0.Origin(knee[k])).norm();
  }
  const int n = static_cast<int>(vars.size());
  const double leg = 0.5 * (length[0] + length[1]);
  const double reach = (1.0 - opt.crouch) * leg;

  // The soles, and the targets from the start posture: each foot turned by the least rotation
  // that makes its sole level, the soles' horizontal offset kept.
  Eigen::Matrix3d target[2];
  Eigen::Vector3d c0[2];
  for (int k = 0; k < 2; ++k) {
    FindSole(tree0, foot[k], out.sole_center[k], out.sole_normal[k]);
    const Eigen::Matrix3d& R = tree0.X_WB(foot[k]).R;
    const Eigen::Quaterniond align =
        Eigen::Quaterniond::FromTwoVectors(R * out.sole_normal[k], -Eigen::Vector3d::UnitZ());
    target[k] = align.toRotationMatrix() * R;
    c0[k] = tree0.X_WB(foot[k]) * out.sole_center[k];
  }
  Eigen::Vector3d offset = c0[0] - c0[1];
  offset.z() = 0;

  // The start of the iteration: each knee bent to the reach (thigh and shank as a triangle),
  // each hip flexed by half of that; the other leg joints as they start.
  std::vector<double> x(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    x[static_cast<size_t>(i)] = std::clamp(q[tree0.body(vars[static_cast<size_t>(i)]).joint.name],
                                           lo[static_cast<size_t>(i)], hi[static_cast<size_t>(i)]);
  for (int k = 0; k < 2; ++k) {
    const double a = (tree0.Origin(knee[k]) - tree0.Origin(hip[k])).norm();
    const double b = (tree0.Origin(foot[k]) - tree0.Origin(knee[k])).norm();
    const double d = (1.0 - opt.crouch) * (a + b);
    const double flex = std::acos(std::clamp((d * d - a * a - b * b) / (2 * a * b), -1.0, 1.0));
    for (int i = 0; i < n; ++i) {
      const size_t u = static_cast<size_t>(i);
      if (vars[u] == knee[k]) x[u] = std::clamp(x[u] + roles.knee_flexion[k] * flex, lo[u], hi[u]);
      if (vars[u] == hip[k])
        x[u] = std::clamp(x[u] + roles.hip_flexion[k] * 0.5 * flex, lo[u], hi[u]);
    }
  }

  const auto posture_at = [&](const std::vector<double>& v) {
    std::map<std::string, double> p = q;
    for (int i = 0; i < n; ++i)
      p[tree0.body(vars[static_cast<size_t>(i)]).joint.name] = v[static_cast<size_t>(i)];
    return p;
  };
  constexpr int kRows = 12;
  const auto residual = [&](const std::vector<double>& v) {
    const KinematicTree t(robot, posture_at(v));
    Eigen::Matrix<double, kRows, 1> r;
    Eigen::Vector3d c[2];
    double dist = 0;
    for (int k = 0; k < 2; ++k) {
      r.segment<3>(3 * k) = leg * RotationError(target[k], t.X_WB(foot[k]).R);
      c[k] = t.X_WB(foot[k]) * out.sole_center[k];
      dist += 0.5 * (t.Origin(foot[k]) - t.Origin(hip[k])).norm();
    }
    r.segment<3>(6) = c[0] - c[1] - offset;
    const Eigen::Vector3d com = t.CenterOfMass();
    r.segment<2>(9) = com.head<2>() - 0.5 * (c[0] + c[1]).head<2>();
    r(11) = dist - reach;
    return r;
  };

  // Damped Gauss-Newton (Levenberg-Marquardt), the joints kept inside their margins.
  Eigen::Matrix<double, kRows, 1> r = residual(x);
  double mu = 1e-3;
  for (int it = 0; it < 300 && r.norm() > 1e-11; ++it) {
    Eigen::MatrixXd J(kRows, n);
    for (int i = 0; i < n; ++i) {
      const double h = 1e-7;
      std::vector<double> xp = x, xm = x;
      xp[static_cast<size_t>(i)] += h;
      xm[static_cast<size_t>(i)] -= h;
      J.col(i) = (residual(xp) - residual(xm)) / (2 * h);
    }
    const Eigen::MatrixXd A = J.transpose() * J + mu * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd dx = A.ldlt().solve(-J.transpose() * r);
    std::vector<double> xn = x;
    for (int i = 0; i < n; ++i) {
      const size_t u = static_cast<size_t>(i);
      xn[u] = std::clamp(x[u] + dx(i), lo[u], hi[u]);
    }
    const Eigen::Matrix<double, kRows, 1> rn = residual(xn);
    if (rn.norm() < r.norm()) {
      x = xn;
      r = rn;
      mu = std::max(mu * 0.3, 1e-12);
    } else {
      mu *= 10;
      if (mu > 1e8) break;
    }
  }

  out.q = posture_at(x);
  const KinematicTree t(robot, out.q);
  Eigen::Vector3d c[2];
  double tilt[2];
  for (int k = 0; k < 2; ++k) {
    c[k] = t.X_WB(foot[k]) * out.sole_center[k];
    const Eigen::Vector3d nW = t.X_WB(foot[k]).R * out.sole_normal[k];
    tilt[k] = std::acos(std::clamp(-nW.z(), -1.0, 1.0));
  }
  const Eigen::Vector3d com = t.CenterOfMass();
  const double off_center = (com.head<2>() - 0.5 * (c[0] + c[1]).head<2>()).norm();
  const double step = std::abs(c[0].z() - c[1].z());
  const double reach_err = std::abs(r(11));
  const double deg = 180.0 / M_PI;
  if (std::max(tilt[0], tilt[1]) * deg > 0.05 || off_center > 0.002 || step > 0.001 ||
      reach_err > 0.001 || (r.segment<3>(6).head<2>()).norm() > 0.001) {
    std::string at_limit;
    for (int i = 0; i < n; ++i) {
      const size_t u = static_cast<size_t>(i);
      if (x[u] <= lo[u] + 1e-9 || x[u] >= hi[u] - 1e-9)
        at_limit += " " + tree0.body(vars[u]).joint.name;
    }
    throw std::runtime_error(fmt::format(
        "no standing posture within the legs' limits and joints ({} leg joints): soles tilted "
        "{:.3f} / {:.3f} deg, CoM {:.1f} mm from the centre of the soles, soles {:.1f} mm apart "
        "in height, hip-to-ankle {:.1f} mm from {:.0f} % of the leg{}",
        n, tilt[0] * deg, tilt[1] * deg, off_center * 1e3, step * 1e3, reach_err * 1e3,
        100 * (1 - opt.crouch), at_limit.empty() ? "" : "; at their margin:" + at_limit));
  }

  out.notes.push_back(fmt::format(
      "standing posture: the {} leg joints solved (hip-to-ankle {:.0f} % of the straight leg, "
      "{:.3f} m), the other joints as they start; soles level within {:.2g} deg, CoM {:.2g} mm "
      "from the middle of the soles at {:.3f} m above them",
      n, 100 * (1 - opt.crouch), leg, std::max(tilt[0], tilt[1]) * deg, off_center * 1e3,
      com.z() - 0.5 * (c[0].z() + c[1].z())));
  for (int k = 0; k < 2; ++k)
    out.notes.push_back(fmt::format("{} knee {} = {:.3f} rad, {} hip pitch {} = {:.3f} rad",
                                    kSide[k], roles.knee[k], out.q[roles.knee[k]], kSide[k],
                                    roles.hip_pitch[k], out.q[roles.hip_pitch[k]]));

  // The holding torques: each sole takes the share of the weight that balances the CoM about the
  // line between the sole centres; each leg joint holds that force and its distal bodies' weight.
  const double weight = robot.TotalMass() * opt.gravity;
  const Eigen::Vector3d across = c[0] - c[1];
  const double s = std::clamp(
      (com - c[1]).head<2>().dot(across.head<2>()) / across.head<2>().squaredNorm(), 0.0, 1.0);
  const double share[2] = {s, 1 - s};
  for (int k = 0; k < 2; ++k) {
    for (int b : t.Path(pelvis, foot[k])) {
      if (!t.Movable(b)) continue;
      const Eigen::Vector3d o = t.Origin(b), a = t.Axis(b);
      Eigen::Vector3d moment = (c[k] - o).cross(Eigen::Vector3d(0, 0, share[k] * weight));
      for (int d = 0; d < static_cast<int>(t.size()); ++d)
        if (t.IsAncestor(b, d))
          moment += (t.X_WB(d) * t.body(d).com - o)
                        .cross(Eigen::Vector3d(0, 0, -t.body(d).mass * opt.gravity));
      const JointDescription& j = t.body(b).joint;
      HoldingTorque h{j.name, t.Revolute(b) ? -a.dot(moment) : 0.0, j.effort};
      out.holding.push_back(h);
      const double ratio = h.effort > 0 ? std::abs(h.torque) / h.effort : 0;
      out.notes.push_back(fmt::format(
          "holding {}: {:.1f} N*m{}{}", h.joint, h.torque,
          h.effort > 0 ? fmt::format(" = {:.0f} % of its effort {:g}", 100 * ratio, h.effort) : "",
          ratio > 0.5 ? " (above 50 %: the servo may not hold it)" : ""));
    }
  }
  return out;
}

}  // namespace ukemi::fall
