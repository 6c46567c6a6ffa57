#pragma once
// hrp4like leaning forward on a wall inclined 10° ahead (thesis §4.4): feet on the ground, arms
// forward, hands on the wall. The state and contacts of the preview's tests and benchmark.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "controller/polytopes/limb_polytope.h"
#include "controller/preview/preview.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"

namespace ukemi::test {

inline std::unique_ptr<World> WallLeanWorld(const RobotDescription& robot) {
  WorldSpec spec;
  spec.sim.gravity = 9.81;
  spec.robot.ground_clearance.reset();
  spec.robot.base_position = Eigen::Vector3d(0, 0, 0.75);
  spec.robot.base_rpy = Eigen::Vector3d(0, 0.2, 0);
  spec.robot.posture = {{"R_SHOULDER_P", -1.3}, {"L_SHOULDER_P", -1.3}, {"R_ELBOW_P", -0.5},
                        {"L_ELBOW_P", -0.5},    {"R_KNEE_P", 0.4},      {"L_KNEE_P", 0.4},
                        {"R_HIP_P", -0.4},      {"L_HIP_P", -0.4},      {"R_ANKLE_P", -0.2},
                        {"L_ANKLE_P", -0.2}};
  return std::make_unique<World>(robot, spec);
}

/// Hands (7 arm joints each) on the wall, feet (6 leg joints each) on the ground, μ = 0.6.
inline std::vector<preview::PreviewContact> WallLeanContacts(const RobotModel& model) {
  const double tilt = 10 * M_PI / 180;
  const Eigen::Vector3d wall(-std::cos(tilt), 0, std::sin(tilt));  // Toward the robot.
  auto joints = [&](const std::string& s, bool hand) {
    return polytopes::JointIndices(
        model, hand ? std::vector<std::string>{s + "_SHOULDER_P", s + "_SHOULDER_R",
                                               s + "_SHOULDER_Y", s + "_ELBOW_P", s + "_WRIST_Y",
                                               s + "_WRIST_P", s + "_WRIST_R"}
                    : std::vector<std::string>{s + "_HIP_Y", s + "_HIP_R", s + "_HIP_P",
                                               s + "_KNEE_P", s + "_ANKLE_P", s + "_ANKLE_R"});
  };
  return {{"lh", "L_hand", Eigen::Vector3d(0, 0, -0.05), joints("L", true), wall, 0.6},
          {"rh", "R_hand", Eigen::Vector3d(0, 0, -0.05), joints("R", true), wall, 0.6},
          {"lf", "L_sole", Eigen::Vector3d::Zero(), joints("L", false), Eigen::Vector3d::UnitZ(),
           0.6},
          {"rf", "R_sole", Eigen::Vector3d::Zero(), joints("R", false), Eigen::Vector3d::UnitZ(),
           0.6}};
}

}  // namespace ukemi::test
