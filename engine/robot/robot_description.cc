#include "engine/robot/robot_description.h"

#include <cmath>

namespace ukemi {

Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Eigen::Matrix3d Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  Ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  Rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  return Rz * Ry * Rx;
}

int RobotDescription::FindBody(const std::string& name) const {
  for (size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].name == name) return static_cast<int>(b);
    for (const auto& merged : bodies[b].merged_links)
      if (merged == name) return static_cast<int>(b);
  }
  return -1;
}

const NamedFrame* RobotDescription::FindFrame(const std::string& name) const {
  for (const auto& f : frames)
    if (f.name == name) return &f;
  return nullptr;
}

int RobotDescription::FindJoint(const std::string& joint_name) const {
  for (size_t b = 0; b < bodies.size(); ++b) {
    const auto& j = bodies[b].joint;
    if (j.name == joint_name && j.type != JointType::kFree && j.type != JointType::kWeld)
      return static_cast<int>(b);
  }
  return -1;
}

std::vector<std::string> RobotDescription::JointNames() const {
  std::vector<std::string> names;
  for (const auto& b : bodies)
    if (b.joint.type != JointType::kFree && b.joint.type != JointType::kWeld)
      names.push_back(b.joint.name);
  return names;
}

double RobotDescription::TotalMass() const {
  double m = 0;
  for (const auto& b : bodies) m += b.mass;
  return m;
}

}  // namespace ukemi
