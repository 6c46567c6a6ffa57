#pragma once
// A humanoid kneeling forward on its knees and hands just after they hit the ground: the
// post-impact state of the adaptive-gain QP's tests and benchmark (thesis §3.3.2). The landing
// points are at rest (an inelastic impact) while the rest of the robot still moves.
#include <Eigen/LU>
#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"

namespace ukemi::test {

struct KneelingCase {
  std::string name, urdf;
  std::vector<std::string> knees, hands;
  std::map<std::string, double> posture;  ///< Joint → angle (clamped into the limits), others 0.
};

inline KneelingCase Hrp4likeKneeling(const std::string& urdf) {
  return {"hrp4like",
          urdf,
          {"R_shank", "L_shank"},
          {"R_wrist", "L_wrist"},
          {{"R_HIP_P", -1.2},
           {"L_HIP_P", -1.2},
           {"R_KNEE_P", 1.4},
           {"L_KNEE_P", 1.4},
           {"R_SHOULDER_P", -1.2},
           {"L_SHOULDER_P", -1.2},
           {"R_ELBOW_P", -0.4},
           {"L_ELBOW_P", -0.4},
           {"CHEST_P", 0.3}}};
}

inline KneelingCase Jvrc1Kneeling(const std::string& urdf) {
  return {"jvrc1",
          urdf,
          {"R_KNEE_S", "L_KNEE_S"},
          {"r_wrist", "l_wrist"},
          {{"R_HIP_P", -1.2},
           {"L_HIP_P", -1.2},
           {"R_KNEE", 1.4},
           {"L_KNEE", 1.4},
           {"R_SHOULDER_P", -1.2},
           {"L_SHOULDER_P", -1.2},
           {"R_ELBOW_P", -0.4},
           {"L_ELBOW_P", -0.4},
           {"WAIST_P", 0.3}}};
}

/// The points of the landing bodies: two across each knee, one per hand (frame coordinates).
inline std::vector<std::pair<std::string, Eigen::Vector3d>> KneelingPoints(const KneelingCase& c) {
  std::vector<std::pair<std::string, Eigen::Vector3d>> out;
  for (const std::string& k : c.knees) {
    out.emplace_back(k, Eigen::Vector3d(0.06, 0.03, -0.05));
    out.emplace_back(k, Eigen::Vector3d(0.06, -0.03, -0.05));
  }
  for (const std::string& h : c.hands) out.emplace_back(h, Eigen::Vector3d::Zero());
  return out;
}

/// The world at the kneeling pose; with `v` (nv, empty: at rest) as generalized speeds.
inline std::unique_ptr<World> KneelingWorld(const RobotDescription& robot, const KneelingCase& c,
                                            const Eigen::VectorXd& v, double effort_scale = 1.0) {
  WorldSpec spec;
  spec.sim.gravity = 9.81;
  spec.robot.ground_clearance.reset();
  spec.robot.base_position = Eigen::Vector3d(0, 0, 0.6);
  spec.robot.base_rpy = Eigen::Vector3d(0.05, 0.7, 0.1);
  spec.robot.effort_scale = effort_scale;
  int j = 0;
  for (const auto& b : robot.bodies) {
    const auto& joint = b.joint;
    if (joint.type != JointType::kRevolute) continue;
    auto it = c.posture.find(joint.name);
    double q = it == c.posture.end() ? 0.0 : it->second;
    if (joint.has_limits) q = std::clamp(q, joint.lower + 0.05, joint.upper - 0.05);
    spec.robot.posture[joint.name] = q;
    if (v.size() > 0) spec.robot.joint_velocity[joint.name] = v(6 + j);
    ++j;
  }
  if (v.size() > 0) {
    spec.robot.base_angular_velocity = v.head<3>();
    spec.robot.base_linear_velocity = v.segment<3>(3);
  }
  return std::make_unique<World>(robot, spec);
}

/// Post-impact speeds: in the null space of the landing points' Jacobians (they are at rest),
/// joints up to `max_joint_speed` [rad/s], from a fixed seed.
inline Eigen::VectorXd PostImpactVelocity(const RobotDescription& robot, const KneelingCase& c,
                                          double max_joint_speed = 1.5) {
  auto rest = KneelingWorld(robot, c, {});
  const RobotModel& m0 = rest->model();
  const auto points = KneelingPoints(c);
  Eigen::MatrixXd Jc(3 * static_cast<int>(points.size()), m0.nv());
  int r = 0;
  for (const auto& [frame, p] : points) {
    Jc.middleRows(r, 3) = m0.PointJacobian(frame, p);
    r += 3;
  }
  const Eigen::MatrixXd N = Eigen::FullPivLU<Eigen::MatrixXd>(Jc).kernel();
  std::mt19937 rng(11);
  std::normal_distribution<double> gauss;
  Eigen::VectorXd z(N.cols());
  for (int i = 0; i < z.size(); ++i) z(i) = gauss(rng);
  Eigen::VectorXd v = N * z;
  return v * (max_joint_speed / v.tail(m0.num_joints()).cwiseAbs().maxCoeff());
}

}  // namespace ukemi::test
