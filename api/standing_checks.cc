#include "api/standing_checks.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "controller/robot/fall_robot.h"
#include "engine/model/robot_model.h"
#include "engine/robot/kinematic_tree.h"
#include "engine/world/world.h"

namespace ukemi {
namespace {

/// A collision sphere's lowest point touching a surface at the initial state.
struct Touch {
  FrameId frame;
  int body = -1;        ///< In the RobotDescription.
  Eigen::Vector3d p_B;  ///< The point in the body frame.
  Eigen::Vector3d p_W;  ///< In the world.
};

std::vector<Touch> Touches(const World& world, const WorldSpec& spec) {
  const RobotModel& model = world.model();
  const RobotDescription& robot = world.robot();
  std::vector<Touch> touches;
  for (const BodyDescription& body : robot.bodies) {
    if (body.collisions.empty()) continue;
    const FrameId f = model.FindFrame(body.name);
    if (f.index < 0) continue;
    const Eigen::Matrix3d R_WB = model.CalcFrameRotation(f);
    for (const CollisionSphere& s : body.collisions) {
      const Eigen::Vector3d c = model.CalcPointPosition(f, s.p_BS);
      bool touching = false;
      for (const SurfaceSpec& surface : spec.surfaces)
        if (surface.kind != SurfaceKind::kMesh &&
            SignedDistance(surface, c) - s.radius <= kTouchTolerance)
          touching = true;
      if (!touching) continue;
      // The sphere's lowest point (gravity is along -z).
      const Eigen::Vector3d down(0, 0, -s.radius);
      touches.push_back({f, static_cast<int>(&body - robot.bodies.data()),
                         s.p_BS + R_WB.transpose() * down, c + down});
    }
  }
  return touches;
}

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

/// Andrew's monotone chain: the convex hull, counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> Hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], p[i]) <= 1e-12) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 2], h[k - 1], p[i - 1]) <= 1e-12) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// Signed distance from `p` to the boundary of the CCW convex polygon (> 0 inside).
double Margin(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  if (poly.empty()) return -1e300;
  double boundary = 1e300;
  bool inside = poly.size() >= 3;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    boundary = std::min(boundary, SegmentDistance(p, a, b));
    if (poly.size() >= 3 && Cross(a, b, p) < 0) inside = false;
  }
  return inside ? boundary : -boundary;
}

std::string FileLine(const std::string& file, int line) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return LineOf(ss.str(), line);
}

Diagnostic Warning(SourceLocation where, std::string source_line, std::string message,
                   std::string hint) {
  Diagnostic d;
  d.severity = Severity::kWarning;
  d.where = std::move(where);
  d.source_line = std::move(source_line);
  d.message = std::move(message);
  d.hint = std::move(hint);
  return d;
}

/// The last `limb NAME` line of the fall-controller file, NAME underlined; the file alone when
/// it has none.
std::pair<SourceLocation, std::string> LimbLine(const std::string& file, const std::string& name) {
  std::pair<SourceLocation, std::string> found{SourceLocation{file, 0, 0, 1}, ""};
  std::ifstream in(file);
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    std::istringstream words(line);
    std::string key, limb;
    if (!(words >> key >> limb) || key != "limb" || limb != name) continue;
    const size_t col = line.find(limb, line.find(key) + key.size());
    found = {SourceLocation{file, no, static_cast<int>(col) + 1, static_cast<int>(limb.size())},
             line};
  }
  return found;
}

bool Prismatic(const RobotDescription& robot, const std::string& joint) {
  const int b = robot.FindJoint(joint);
  return b >= 0 && robot.bodies[static_cast<size_t>(b)].joint.type == JointType::kPrismatic;
}

}  // namespace

std::optional<StandingSupport> SupportAtStart(const World& world, const WorldSpec& spec) {
  if (world.model().joint_velocity_offset() == 0) return std::nullopt;
  const std::vector<Touch> touches = Touches(world, spec);
  if (touches.empty()) return std::nullopt;
  std::vector<Eigen::Vector2d> points;
  for (const Touch& t : touches) points.push_back(t.p_W.head<2>());
  StandingSupport s;
  s.polygon = Hull(points);
  s.com = world.model().Com().head<2>();
  s.margin = Margin(s.polygon, s.com);
  return s;
}

std::optional<std::vector<double>> HoldingTorques(const World& world, const WorldSpec& spec) {
  const RobotModel& model = world.model();
  const int nv = model.nv(), off = model.joint_velocity_offset(), nj = model.num_joints();
  Eigen::MatrixXd J_com(3, nv);
  model.CalcComJacobian(J_com);
  // The generalized gravity force: dV/dq with V = m g z_com.
  const Eigen::VectorXd gravity = model.total_mass() * spec.sim.gravity * J_com.row(2).transpose();
  Eigen::VectorXd tau = gravity.tail(nj);
  if (off > 0) {
    const std::vector<Touch> touches = Touches(world, spec);
    if (touches.empty()) return std::nullopt;
    Eigen::MatrixXd J_c(3 * static_cast<Eigen::Index>(touches.size()), nv);
    for (size_t i = 0; i < touches.size(); ++i)
      model.CalcPointJacobian(touches[i].frame, touches[i].p_B,
                              J_c.middleRows(3 * static_cast<Eigen::Index>(i), 3));
    // Contact forces f that balance the base (J_c,base^T f = gravity_base), least norm.
    const Eigen::MatrixXd A = J_c.leftCols(off).transpose();
    const Eigen::VectorXd f = A.completeOrthogonalDecomposition().solve(gravity.head(off));
    tau -= J_c.rightCols(nj).transpose() * f;
  }
  return std::vector<double>(tau.data(), tau.data() + tau.size());
}

bool SampledPdStable(double K, double B, double inertia, double period_s) {
  // x'' = u / I with u = -K x - B x' held over each period T: with a = K T^2 / I and
  // b = B T / I the characteristic polynomial is z^2 - (2 - a/2 - b) z + (1 - b + a/2); Jury's
  // conditions give a > 0, b < 2 (B T < 2 I) and a < 2 b (K T < 2 B).
  if (!(inertia > 0) || !(period_s > 0)) return true;
  return K >= 0 && B * period_s < 2 * inertia && K * period_s < 2 * B;
}

std::vector<Diagnostic> StartWarnings(const Scenario& scenario, const World& world,
                                      const fall::FallRobot* fall_robot) {
  std::vector<Diagnostic> out;
  const WorldSpec& spec = scenario.world;
  const RobotDescription& robot = world.robot();
  const RobotModel& model = world.model();
  const SourceLocation robot_where = spec.robot.where;
  const std::string robot_line = FileLine(robot_where.file, robot_where.line);
  const SourceLocation posture_where = scenario.posture ? scenario.posture->where : robot_where;
  const std::string posture_line = scenario.posture ? scenario.posture->source_line : robot_line;

  // The CoM over the support.
  if (const std::optional<StandingSupport> s = SupportAtStart(world, spec);
      s && s->margin < kComEdgeMargin) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const Eigen::Vector2d& p : s->polygon) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
    const std::string where = s->margin >= 0
                                  ? fmt::format("{:.1f} cm inside the edge of", 100 * s->margin)
                                  : fmt::format("{:.1f} cm outside", -100 * s->margin);
    out.push_back(Warning(
        posture_where, posture_line,
        fmt::format("at the start the CoM is {} the support polygon (closer than {:.0f} cm to "
                    "its edge): the robot may tip over by itself",
                    where, 100 * kComEdgeMargin),
        fmt::format("move the CoM over the feet: change the posture (the ankle and hip pitch "
                    "joints) or the base's orientation; the CoM is over ({:.3f}, {:.3f}) m, the "
                    "support spans x [{:.3f}, {:.3f}] m, y [{:.3f}, {:.3f}] m",
                    s->com.x(), s->com.y(), x0, x1, y0, y1)));
  }

  // Joints too weak to hold the posture.
  const std::vector<std::string>& names = model.joint_names();
  if (const std::optional<std::vector<double>> tau = HoldingTorques(world, spec)) {
    for (size_t j = 0; j < names.size(); ++j) {
      const double effort = model.joint_effort()(static_cast<Eigen::Index>(j));
      if (!std::isfinite(effort) || effort <= 0 || std::abs((*tau)[j]) <= effort) continue;
      const char* unit = Prismatic(robot, names[j]) ? "N" : "N*m";
      out.push_back(Warning(
          posture_where, posture_line,
          fmt::format("joint '{}' needs {:.3g} {} to hold the start posture against gravity, "
                      "more than its effort limit {:.3g} {}: it gives way",
                      names[j], std::abs((*tau)[j]), unit, effort, unit),
          fmt::format("change the posture so that '{}' carries less (the posture file, or "
                      "'joint {} = ...'), or raise the limits ('robot ... effort scale F')",
                      names[j], names[j])));
    }
  }

  // Servo gains a sampled PD cannot hold at the control period.
  Eigen::MatrixXd H;
  model.CalcMassMatrix(H);
  const std::vector<Gains> gains = world.initial_gains();
  const std::vector<double>& armature = world.joint_armature();
  const double T = scenario.controller.period_s;
  const int off = model.joint_velocity_offset();
  // A joint between the root and a body standing on a surface moves the rest of the robot about
  // its axis, the limb below it held by the ground: its inertia is the larger of that and its
  // diagonal of M (what it moves with the limb in the air) (docs/robots.md, "Servo gains from
  // the robot").
  const std::vector<Touch> touching = Touches(world, spec);
  const KinematicTree tree(robot, spec.robot.posture);
  for (size_t j = 0; j < names.size() && j < gains.size(); ++j) {
    double I = H(off + static_cast<Eigen::Index>(j), off + static_cast<Eigen::Index>(j));
    const int b = robot.FindJoint(names[j]);
    const bool stance =
        b >= 0 && std::any_of(touching.begin(), touching.end(),
                              [&](const Touch& t) { return tree.IsAncestor(b, t.body); });
    if (stance)
      I = std::max(I, tree.AxisInertia(b, false) +
                          (j < world.joint_armature().size() ? world.joint_armature()[j] : 0.0));
    if (SampledPdStable(gains[j].K, gains[j].B, I, T)) continue;
    const bool prismatic = Prismatic(robot, names[j]);
    const char* inertia_unit = prismatic ? "kg" : "kg*m^2";
    const double a = j < armature.size() ? armature[j] : 0.0;
    out.push_back(Warning(
        robot_where, robot_line,
        fmt::format("joint '{}': its servo gains K = {:.4g}, B = {:.4g} are unstable when "
                    "sampled every {:.4g} ms on its inertia {:.4g} {} (armature {:.4g} "
                    "included): a PD sampled every T needs B*T < 2*I and K*T < 2*B",
                    names[j], gains[j].K, gains[j].B, 1e3 * T, I, inertia_unit, a, inertia_unit),
        fmt::format("give the joint armature (rotor_inertia.txt beside the URDF, or 'joint {} "
                    "armature A {}'; with the default gains I must exceed K*T^2 = {:.3g} {}), "
                    "lower its gains ('joint {} gains K ... B ...'), or shorten the control "
                    "period ('controller ... period ...')",
                    names[j], inertia_unit, gains[j].K * T * T, inertia_unit, names[j])));
  }

  // Light links without armature.
  std::vector<double> moved(robot.bodies.size(), 0.0);
  for (size_t b = robot.bodies.size(); b-- > 0;) {
    moved[b] += robot.bodies[b].mass;
    if (robot.bodies[b].parent >= 0) moved[static_cast<size_t>(robot.bodies[b].parent)] += moved[b];
  }
  const double total = robot.TotalMass();
  std::vector<std::string> light;
  for (size_t j = 0; j < names.size(); ++j) {
    const int b = robot.FindJoint(names[j]);
    if (b < 0 || (j < armature.size() && armature[j] > 0)) continue;
    if (moved[static_cast<size_t>(b)] < kLightLinkMassFraction * total)
      light.push_back(fmt::format("{} ({:.3g} kg)", names[j], moved[static_cast<size_t>(b)]));
  }
  if (!light.empty()) {
    std::string list;
    for (size_t i = 0; i < light.size() && i < 8; ++i) list += (i ? ", " : "") + light[i];
    if (light.size() > 8) list += fmt::format(" and {} more", light.size() - 8);
    out.push_back(Warning(
        robot_where, robot_line,
        fmt::format("{} light link{} no armature (the mass the joint moves is below {:.0f} "
                    "% of the robot's {:.3g} kg): {}",
                    light.size(), light.size() == 1 ? " has" : "s have",
                    100 * kLightLinkMassFraction, total, list),
        "give their joints the motors' reflected rotor inertia (N^2*J) in rotor_inertia.txt "
        "beside the URDF, or 'joint NAME armature A kg*m^2' (docs/engine.md)"));
  }

  // The fall-controller file's limbs.
  if (fall_robot != nullptr) {
    for (const auto& [name, limb] : fall_robot->limbs) {
      const bool knee = name.size() >= 5 && name.compare(name.size() - 5, 5, "_knee") == 0;
      const size_t needed = std::max<size_t>(knee ? 2 : 3, limb.comply.size() + 1);
      if (limb.chain.size() < needed) {
        const auto [where, line] = LimbLine(fall_robot->file, name);
        out.push_back(Warning(
            where, line,
            fmt::format("limb '{}' has {} frame{} in its chain, fewer than {}: Def. 1 cannot see "
                        "every link the limb lands through",
                        name, limb.chain.size(), limb.chain.size() == 1 ? "" : "s", needed),
            knee ? "list the shank and the thigh: 'chain SHANK THIGH' (docs/robots.md)"
                 : "list the frames whose origins are the limb's joints from the impacting body "
                   "toward the root, nearest first: hand, forearm, upper arm; foot, shank, thigh "
                   "(docs/robots.md)"));
      }
      const NamedFrame* frame = robot.FindFrame(limb.frame);
      const int body = frame ? frame->body : robot.FindBody(limb.frame);
      if (body >= 0 && robot.bodies[static_cast<size_t>(body)].collisions.empty()) {
        const auto [where, line] = LimbLine(fall_robot->file, name);
        out.push_back(Warning(
            where, line,
            fmt::format("limb '{}' lands on '{}' (body '{}'), which has no collision geometry: "
                        "its landing is never felt",
                        name, limb.frame, robot.bodies[static_cast<size_t>(body)].name),
            "give that link a <collision> in the URDF, or name a frame of a body that has one"));
      }
    }
  }
  return out;
}

}  // namespace ukemi
