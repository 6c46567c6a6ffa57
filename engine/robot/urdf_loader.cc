// URDF → RobotDescription. Two passes over the same text: TinyXML (which urdfdom itself uses)
// gives every element's line and column, so that we can check what urdfdom accepts silently
// (non-positive masses, missing meshes, unknown joint types) and point at the offending text
// (urdf_prevalidate.cc); urdfdom then builds the kinematic tree we convert here, fixed joints
// merged, and the moving bodies' inertias are checked (or repaired) on the merged bodies.
#include "engine/robot/urdf_loader.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <set>
#include <sstream>

#include "engine/common/error.h"
#include "engine/robot/contact_spheres.h"
#include "engine/robot/joint_table.h"
#include "engine/robot/mesh_loader.h"
#include "engine/robot/package_uri.h"
#include "engine/robot/urdf_prevalidate_internal.h"
#include "engine/robot/xml_location.h"

namespace fs = std::filesystem;

namespace ukemi {
namespace {

constexpr double kMasslessBodyMass = 1e-3;      // [kg] given to a movable link without inertia
constexpr double kMasslessBodyInertia = 1e-7;   // [kg m^2]

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// Collects urdfdom's console messages instead of letting it print them.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages += text + "\n";
  }
  std::string messages;
};

Pose FromUrdf(const urdf::Pose& X) {
  Pose out;
  out.p = Eigen::Vector3d(X.position.x, X.position.y, X.position.z);
  double qx, qy, qz, qw;
  X.rotation.getQuaternion(qx, qy, qz, qw);
  const double n = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
  qx /= n; qy /= n; qz /= n; qw /= n;
  out.R << 1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw),
      2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw),
      2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy);
  return out;
}

Pose JointMotion(const urdf::Joint& j, double q) {
  const Eigen::Vector3d axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized();
  Pose m;
  if (j.type == urdf::Joint::PRISMATIC) m.p = q * axis;
  else m.R = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  return m;
}

struct Builder {
  UrdfContext& ctx;
  const TiXmlElement* robot_xml;
  RobotDescription out;
  std::map<std::string, const TiXmlElement*> link_xml, joint_xml;
  std::set<int> with_inertial;  ///< Bodies one of whose links has an <inertial>.

  void AddInertial(BodyDescription& body, const urdf::Link& link, const Pose& X_BL) {
    if (!link.inertial) return;
    const auto& in = *link.inertial;
    const Pose X_BI = X_BL * FromUrdf(in.origin);
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d I_B = X_BI.R * I * X_BI.R.transpose();
    const double m_new = body.mass + in.mass;
    const Eigen::Vector3d com = (body.mass * body.com + in.mass * X_BI.p) / m_new;
    auto shift = [](double m, const Eigen::Vector3d& d) {
      return (m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose())).eval();
    };
    body.inertia = body.inertia + shift(body.mass, body.com - com) + I_B + shift(in.mass, X_BI.p - com);
    body.com = com;
    body.mass = m_new;
  }

  SourceLocation LinkLoc(const std::string& link) const {
    auto it = link_xml.find(link);
    return it == link_xml.end() ? SourceLocation{ctx.path} : ctx.At(it->second);
  }

  Shape ToShape(const urdf::Geometry& g, const SourceLocation& where) {
    Shape s;
    switch (g.type) {
      case urdf::Geometry::SPHERE:
        s.kind = ShapeKind::kSphere;
        s.radius = static_cast<const urdf::Sphere&>(g).radius;
        break;
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        s.kind = ShapeKind::kBox;
        s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        s.kind = ShapeKind::kCylinder;
        s.radius = c.radius;
        s.length = c.length;
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        s.kind = ShapeKind::kMesh;
        s.mesh_path = ResolveUri(m.filename, ctx.path);
        s.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
        LoadMesh(s.mesh_path, where);  // Fails early, at the URDF position, if unreadable.
        break;
      }
    }
    return s;
  }

  void AddGeometry(BodyDescription& body, const urdf::Link& link, const Pose& X_BL) {
    const SourceLocation where = LinkLoc(link.name);
    int k = 0;
    for (const auto& v : link.visual_array) {
      if (!v || !v->geometry) continue;
      Visual vis;
      vis.name = v->name.empty() ? link.name + "_visual_" + std::to_string(k) : v->name;
      vis.X_BG = X_BL * FromUrdf(v->origin);
      vis.shape = ToShape(*v->geometry, where);
      if (v->material)
        vis.rgba = Eigen::Vector4d(v->material->color.r, v->material->color.g,
                                   v->material->color.b, v->material->color.a);
      body.visuals.push_back(std::move(vis));
      ++k;
    }
    k = 0;
    for (const auto& c : link.collision_array) {
      if (!c || !c->geometry) continue;
      const std::string name = c->name.empty() ? link.name + "_collision_" + std::to_string(k) : c->name;
      for (auto& sphere : ContactSpheresFor(name, ToShape(*c->geometry, where), X_BL * FromUrdf(c->origin), where))
        body.collisions.push_back(std::move(sphere));
      ++k;
    }
  }

  /// Adds `link` (posed X_BL in body `b`) and, recursively, its subtree.
  void Visit(const urdf::Link& link, int b, const Pose& X_BL) {
    {
      BodyDescription& body = out.bodies[static_cast<size_t>(b)];
      if (link.inertial) with_inertial.insert(b);
      AddInertial(body, link, X_BL);
      AddGeometry(body, link, X_BL);
      if (body.name != link.name) body.merged_links.push_back(link.name);
      out.frames.push_back({link.name, b, X_BL});
    }
    for (const auto& child : link.child_links) {
      const urdf::Joint& j = *child->parent_joint;
      const Pose X_PJ = X_BL * FromUrdf(j.parent_to_joint_origin_transform);
      if (j.type == urdf::Joint::FIXED || j.mimic) {
        double q = 0;
        if (j.mimic) {
          q = j.mimic->offset;
          out.locked_mimics.push_back({j.name, j.mimic->joint_name, j.mimic->multiplier, j.mimic->offset});
        }
        Visit(*child, b, X_PJ * JointMotion(j, q));
        continue;
      }
      BodyDescription nb;
      nb.name = child->name;
      nb.parent = b;
      nb.joint = ToJoint(j, X_PJ);
      out.bodies.push_back(std::move(nb));
      Visit(*child, static_cast<int>(out.bodies.size()) - 1, Pose{});
    }
  }

  JointDescription ToJoint(const urdf::Joint& j, const Pose& X_PJ) {
    JointDescription jd;
    jd.name = j.name;
    jd.X_PJ = X_PJ;
    jd.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
    auto it = joint_xml.find(j.name);
    jd.where = it == joint_xml.end() ? SourceLocation{ctx.path} : ctx.At(it->second);
    if (jd.axis.norm() < 1e-9) {
      ctx.Error(jd.where, "joint '" + j.name + "' has a zero axis", "expected <axis xyz=\"0 0 1\"/>");
      jd.axis = Eigen::Vector3d::UnitZ();
    }
    jd.axis.normalize();
    switch (j.type) {
      case urdf::Joint::REVOLUTE: jd.type = JointType::kRevolute; break;
      case urdf::Joint::CONTINUOUS: jd.type = JointType::kContinuous; break;
      case urdf::Joint::PRISMATIC: jd.type = JointType::kPrismatic; break;
      default: jd.type = JointType::kWeld; break;
    }
    if (j.limits) {
      jd.effort = std::abs(j.limits->effort);
      jd.velocity = std::abs(j.limits->velocity);
      if (jd.type != JointType::kContinuous) {
        jd.has_limits = true;
        jd.lower = j.limits->lower;
        jd.upper = j.limits->upper;
        if (!(jd.lower <= jd.upper))
          ctx.Error(jd.where, "joint '" + j.name + "' has lower limit above its upper limit",
                    "expected lower <= upper");
      }
    } else if (jd.type == JointType::kRevolute || jd.type == JointType::kPrismatic) {
      ctx.Error(jd.where, "joint '" + j.name + "' has no <limit>",
                "revolute and prismatic joints need <limit lower=.. upper=.. effort=.. velocity=../>");
    }
    return jd;
  }
};

}  // namespace

namespace {

/// The file's XML (TinyXML, for positions): a <robot> root, prevalidated.
const TiXmlElement* ParseXml(UrdfContext& ctx, TiXmlDocument& doc) {
  const std::string& path = ctx.path;
  if (!fs::is_regular_file(path))
    throw InputError(SourceLocation{path}, "cannot open URDF file '" + path + "': no such file",
                     "robot paths are relative to the scenario file, then to robots/");
  ctx.text = ReadFile(path);
  doc.Parse(ctx.text.c_str());
  if (doc.Error()) {
    SourceLocation loc{path, std::max(1, doc.ErrorRow()), std::max(1, doc.ErrorCol()), 1};
    throw InputError(loc, std::string("malformed XML: ") + doc.ErrorDesc(), {},
                     LineOf(ctx.text, loc.line));
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot")
    throw InputError(ctx.At(robot), "expected a <robot> root element", {},
                     LineOf(ctx.text, robot ? robot->Row() : 0));
  PrevalidateUrdf(robot, ctx);
  if (!ctx.errors.empty()) throw InputError(ctx.errors);
  return robot;
}

/// urdfdom's model of the same text; its console messages become the error's text.
urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const UrdfContext& ctx) {
  static std::mutex mutex;  // console_bridge's handler is process-wide.
  std::lock_guard<std::mutex> lock(mutex);
  CaptureHandler capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(ctx.text);
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    std::string msg = capture.messages;
    while (!msg.empty() && msg.back() == '\n') msg.pop_back();
    throw InputError(SourceLocation{ctx.path},
                     "invalid URDF: " + (msg.empty() ? "rejected by urdfdom" : msg));
  }
  return model;
}

/// The bodies from the root down: a fixed base joined to 'world', or a free root.
void BuildBodies(Builder& b, const urdf::ModelInterface& model) {
  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) throw InputError(SourceLocation{b.ctx.path}, "URDF has no root link");
  try {
    if (root->name == "world") {
      b.out.fixed_base = true;
      if (root->child_links.size() != 1)
        throw InputError(b.LinkLoc("world"), "link 'world' must have exactly one child",
                         "a fixed-base robot joins one link to 'world'");
      const urdf::Link& first = *root->child_links.front();
      const urdf::Joint& j = *first.parent_joint;
      BodyDescription body;
      body.name = first.name;
      body.joint = b.ToJoint(j, FromUrdf(j.parent_to_joint_origin_transform));
      b.out.bodies.push_back(std::move(body));
      b.Visit(first, 0, Pose{});
    } else {
      BodyDescription body;
      body.name = root->name;
      body.joint.name = "root";
      body.joint.type = JointType::kFree;
      b.out.bodies.push_back(std::move(body));
      b.Visit(*root, 0, Pose{});
    }
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics()) b.ctx.errors.push_back(d);
  }
  if (!b.ctx.errors.empty()) throw InputError(b.ctx.errors);
}

/// A length for the body's inertia floor: the largest distance from its COM to what it carries
/// (its joint, its children's joints, its frames, its contact spheres' surfaces); for a body that
/// carries nothing, the side of a cube of water of its mass.
double BodySize(const RobotDescription& robot, int b) {
  const BodyDescription& body = robot.bodies[static_cast<size_t>(b)];
  double size = body.com.norm();
  for (const BodyDescription& child : robot.bodies)
    if (child.parent == b) size = std::max(size, (child.joint.X_PJ.p - body.com).norm());
  for (const NamedFrame& f : robot.frames)
    if (f.body == b) size = std::max(size, (f.X_BF.p - body.com).norm());
  for (const CollisionSphere& c : body.collisions)
    size = std::max(size, (c.p_BS - body.com).norm() + c.radius);
  if (size > 0) return size;
  return std::cbrt(body.mass / 1000.0);
}

std::string Moments(const Eigen::Vector3d& e) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", e(0), e(1), e(2));
  return buf;
}

/// The moving bodies (fixed joints merged): a body whose links declare no mass gets 1 g (and a
/// warning) so that it can move; one whose links declare a total mass of 0 is an error; one
/// whose inertia is impossible is an error, or with `repair inertia` gets the nearest valid one.
void ValidateMovingBodies(Builder& b, const UrdfOptions& options) {
  RobotDescription& robot = b.out;
  for (size_t i = 0; i < robot.bodies.size(); ++i) {
    BodyDescription& body = robot.bodies[i];
    if (body.joint.type == JointType::kWeld) continue;  // Welded to the world: it never moves.
    const auto at = b.ctx.inertia_at.find(body.name);
    const SourceLocation where = at != b.ctx.inertia_at.end() ? at->second : b.LinkLoc(body.name);
    std::string merged;
    for (const std::string& m : body.merged_links) merged += (merged.empty() ? "" : ", ") + m;
    const std::string with =
        merged.empty() ? "" : " (with the links merged into it: " + merged + ")";
    const std::string moves = body.joint.type == JointType::kFree
                                  ? "the floating root"
                                  : "moved by joint '" + body.joint.name + "'";
    if (!b.with_inertial.count(static_cast<int>(i))) {
      body.mass = kMasslessBodyMass;
      body.inertia = kMasslessBodyInertia * Eigen::Matrix3d::Identity();
      b.out.warnings.push_back(
          {Severity::kWarning,
           b.LinkLoc(body.name),
           "link '" + body.name + "' has no mass; given 1 g so that it can move",
           {},
           LineOf(b.ctx.text, b.LinkLoc(body.name).line)});
      continue;
    }
    if (!(body.mass > 0)) {
      const auto m = b.ctx.mass_at.find(body.name);
      b.ctx.Error(m != b.ctx.mass_at.end() ? m->second : where,
                  "link '" + body.name + "' (" + moves + ") has no mass" + with,
                  "a moving body needs a mass > 0 (massless links must hang on fixed joints)");
      continue;
    }
    const std::string problem = InertiaProblem(body.inertia);
    if (problem.empty()) continue;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(body.inertia);
    if (!options.repair_inertia) {
      b.ctx.Error(where,
                  "link '" + body.name + "' (" + moves + ") has a physically impossible inertia" +
                      with + ": principal moments " + Moments(es.eigenvalues()) + " kg*m^2, " +
                      problem,
                  "write 'repair inertia' on the scenario's robot line (or --set "
                  "robot.repair=inertia) to use the nearest valid inertia (docs/robots.md)");
      continue;
    }
    const Eigen::Matrix3d repaired =
        RepairInertia(body.inertia, body.mass, BodySize(robot, static_cast<int>(i)));
    InertiaRepair r;
    r.link = body.name;
    r.where = where;
    r.reason = problem;
    r.before = es.eigenvalues();
    const Eigen::Matrix3d& V = es.eigenvectors();
    r.after = (V.transpose() * repaired * V).diagonal();
    r.max_change = (r.after - r.before).cwiseAbs().maxCoeff();
    body.inertia = repaired;
    robot.inertia_repairs.push_back(std::move(r));
  }
  if (!b.ctx.errors.empty()) throw InputError(b.ctx.errors);
}

}  // namespace

std::string InertiaProblem(const Eigen::Matrix3d& I) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  const Eigen::Vector3d e = es.eigenvalues();  // Ascending.
  const double scale = e.cwiseAbs().maxCoeff();
  if (!(scale > 0) || !std::isfinite(scale)) return "the tensor is zero";
  const double tol = 1e-9 * scale;
  if (e(0) <= tol) return "it is not positive definite (a principal moment <= 0)";
  if (e(0) + e(1) < e(2) - tol)
    return "the triangle inequality fails (the two smaller moments sum below the largest)";
  return "";
}

Eigen::Matrix3d RepairInertia(const Eigen::Matrix3d& I, double mass, double size) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  Eigen::Vector3d e = es.eigenvalues();  // Ascending: a <= b <= c.
  const double floor = 1e-3 * mass * size * size;
  for (int k = 0; k < 3; ++k) e(k) = std::max(e(k), floor);  // Monotone: still ascending.
  // Onto a + b = c, with a margin of 1e-9 c so that rounding keeps it valid.
  const double excess = e(2) - e(0) - e(1) + 1e-9 * e(2);
  if (excess > 0) {
    e(0) += excess / 3;
    e(1) += excess / 3;
    e(2) -= excess / 3;
  }
  const Eigen::Matrix3d& V = es.eigenvectors();
  const Eigen::Matrix3d out = V * e.asDiagonal() * V.transpose();
  return (0.5 * (out + out.transpose())).eval();
}

RobotDescription LoadUrdf(const std::string& path, const UrdfOptions& options) {
  UrdfContext ctx;
  ctx.path = path;
  TiXmlDocument doc;
  const TiXmlElement* robot = ParseXml(ctx, doc);
  const urdf::ModelInterfaceSharedPtr model = ParseWithUrdfdom(ctx);

  Builder b{ctx, robot, {}, {}, {}, {}};
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link"))
    if (l->Attribute("name")) b.link_xml[l->Attribute("name")] = l;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint"))
    if (j->Attribute("name")) b.joint_xml[j->Attribute("name")] = j;
  b.out.name = model->getName();
  b.out.urdf_path = fs::absolute(path).lexically_normal().string();
  BuildBodies(b, *model);
  ValidateMovingBodies(b, options);
  b.out.rotor_inertia_file = ApplyRotorInertiaFile(b.out);
  if (b.out.rotor_inertia_file.empty() && !b.out.JointNames().empty())
    b.out.warnings.push_back({Severity::kNote, SourceLocation{path},
                              std::string("no ") + kRotorInertiaFile +
                                  " beside the URDF: joints have no armature (rotor inertia 0)",
                              {}, {}});
  return std::move(b.out);
}

std::map<std::string, double> LoadPosture(const std::string& path, const RobotDescription& robot) {
  if (!fs::is_regular_file(path))
    throw InputError(SourceLocation{path}, "cannot open posture file '" + path + "'");
  std::map<std::string, double> posture;
  for (const JointTableRow& row :
       ReadJointTable(path, robot, 1, 1, "'JOINT VALUE' (radians or metres)"))
    posture[row.joint] = row.values[0];
  return posture;
}

}  // namespace ukemi
