#include "bench/engine/sphere_urdf.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace ukemi::bench {
namespace {

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string Triple(const Eigen::Vector3d& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }

/// URDF roll-pitch-yaw of R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d RpyOf(const Eigen::Matrix3d& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

std::string Origin(const Pose& X) {
  return "<origin xyz=\"" + Triple(X.p) + "\" rpy=\"" + Triple(RpyOf(X.R)) + "\"/>";
}

}  // namespace

std::string SphereModelUrdf(const RobotDescription& robot) {
  std::string out = "<robot name=\"" + robot.name + "\">\n";
  for (const BodyDescription& b : robot.bodies) {
    const Eigen::Matrix3d& I = b.inertia;
    out += "  <link name=\"" + b.name + "\">\n    <inertial>" + Origin(Pose{b.com, {}}) +
           "<mass value=\"" + Num(b.mass) + "\"/><inertia ixx=\"" + Num(I(0, 0)) + "\" ixy=\"" +
           Num(I(0, 1)) + "\" ixz=\"" + Num(I(0, 2)) + "\" iyy=\"" + Num(I(1, 1)) + "\" iyz=\"" +
           Num(I(1, 2)) + "\" izz=\"" + Num(I(2, 2)) + "\"/></inertial>\n";
    for (const CollisionSphere& s : b.collisions)
      out += "    <collision>" + Origin(Pose{s.p_BS, {}}) + "<geometry><sphere radius=\"" +
             Num(s.radius) + "\"/></geometry></collision>\n";
    out += "  </link>\n";
  }
  for (const BodyDescription& b : robot.bodies) {
    if (b.parent < 0) continue;
    const JointDescription& j = b.joint;
    const char* type = "fixed";
    switch (j.type) {
      case JointType::kRevolute: type = "revolute"; break;
      case JointType::kContinuous: type = "continuous"; break;
      case JointType::kPrismatic: type = "prismatic"; break;
      case JointType::kFree:
      case JointType::kWeld: break;
    }
    out += "  <joint name=\"" + j.name + "\" type=\"" + type + "\"><parent link=\"" +
           robot.bodies[static_cast<size_t>(b.parent)].name + "\"/><child link=\"" + b.name +
           "\"/>" + Origin(j.X_PJ);
    if (j.type != JointType::kWeld && j.type != JointType::kFree) {
      out += "<axis xyz=\"" + Triple(j.axis) + "\"/>";
      if (j.has_limits)
        out += "<limit lower=\"" + Num(j.lower) + "\" upper=\"" + Num(j.upper) + "\" effort=\"" +
               Num(j.effort) + "\" velocity=\"" + Num(j.velocity) + "\"/>";
    }
    out += "</joint>\n";
  }
  return out + "</robot>\n";
}

}  // namespace ukemi::bench
