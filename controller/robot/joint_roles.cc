#include "controller/robot/joint_roles.h"

#include <algorithm>
#include <set>

#include "controller/robot/fall_robot.h"

namespace ukemi {
namespace {

bool Movable(const JointDescription& j) {
  return j.type == JointType::kRevolute || j.type == JointType::kContinuous ||
         j.type == JointType::kPrismatic;
}

int BodyOfFrame(const RobotDescription& robot, const std::string& frame) {
  if (const NamedFrame* f = robot.FindFrame(frame)) return f->body;
  return robot.FindBody(frame);
}

/// The movable joints of a limb's chain, nearest the impacting body first: those of the bodies
/// from the chain's first frame up to its last (the last one's joint included). A chain whose
/// last frame is not an ancestor of its first gives the joints of its frames' bodies.
std::vector<std::string> ChainJoints(const fall::Limb& limb, const RobotDescription& robot) {
  std::vector<std::string> joints;
  auto add = [&](int body) {
    if (body < 0 || static_cast<size_t>(body) >= robot.bodies.size()) return;
    const JointDescription& j = robot.bodies[static_cast<size_t>(body)].joint;
    if (Movable(j) && std::find(joints.begin(), joints.end(), j.name) == joints.end())
      joints.push_back(j.name);
  };
  const std::vector<std::string>& chain =
      limb.chain.empty() ? std::vector<std::string>{limb.frame} : limb.chain;
  const int first = BodyOfFrame(robot, chain.front());
  const int last = BodyOfFrame(robot, chain.back());
  std::vector<int> path;
  for (int b = first; b >= 0; b = robot.bodies[static_cast<size_t>(b)].parent) {
    path.push_back(b);
    if (b == last) break;
  }
  if (!path.empty() && path.back() == last) {
    for (int b : path) add(b);
  } else {
    for (const std::string& f : chain) add(BodyOfFrame(robot, f));
  }
  return joints;
}

std::string KneeOf(const fall::FallRobot& file, const RobotDescription& robot,
                   const std::string& limb) {
  const auto it = file.limbs.find(limb);
  if (it == file.limbs.end()) return "";
  const int body = BodyOfFrame(robot, it->second.frame);
  if (body < 0 || static_cast<size_t>(body) >= robot.bodies.size()) return "";
  const JointDescription& j = robot.bodies[static_cast<size_t>(body)].joint;
  return Movable(j) ? j.name : "";
}

}  // namespace

JointRoles JointRolesOf(const fall::FallRobot& file, const RobotDescription& robot) {
  JointRoles roles;
  roles.file = file.file;
  std::set<std::string> named;
  for (const auto& [name, limb] : file.limbs) {
    for (const std::string& j : ChainJoints(limb, robot)) named.insert(j);
    named.insert(limb.comply.begin(), limb.comply.end());
  }
  for (int s = 0; s < 2; ++s) {
    if (!file.elbow[s].empty()) named.insert(file.elbow[s]);
    named.insert(file.arm_joints[s].begin(), file.arm_joints[s].end());
  }
  for (const std::string& j : robot.JointNames())
    if (named.count(j)) roles.plotted.push_back(j);
  roles.knee[0] = KneeOf(file, robot, "left_knee");
  roles.knee[1] = KneeOf(file, robot, "right_knee");
  if (const auto foot = file.limbs.find("right_foot"); foot != file.limbs.end()) {
    roles.leg = ChainJoints(foot->second, robot);
    std::reverse(roles.leg.begin(), roles.leg.end());
  }
  return roles;
}

}  // namespace ukemi
