#pragma once
// RobotModel filled from Simbody's SimbodyMatterSubsystem at a given State. Internal to the
// engine: controllers see only RobotModel (robot_model.h).
#include <Simbody.h>

#include <map>

#include "engine/model/robot_model.h"
#include "engine/robot/robot_description.h"

namespace ukemi {

class SimbodyRobotModel final : public RobotModel {
 public:
  /// `mobods[b]` is the mobilized body of robot.bodies[b]; `state` must outlive the model and
  /// be realized to at least Stage::Velocity before queries (World does this at each tick).
  /// `effort_scale` multiplies the joints' effort limits (RobotSpec::effort_scale).
  SimbodyRobotModel(const SimTK::SimbodyMatterSubsystem& matter, const RobotDescription& robot,
                    std::vector<SimTK::MobilizedBodyIndex> mobods, double gravity,
                    double effort_scale = 1.0);
  void set_state(const SimTK::State* state) { state_ = state; }

  int nv() const override;
  int num_joints() const override { return static_cast<int>(joint_names_.size()); }
  int joint_velocity_offset() const override { return fixed_base_ ? 0 : 6; }
  const std::vector<std::string>& joint_names() const override { return joint_names_; }
  const Eigen::VectorXd& joint_lower() const override { return lower_; }
  const Eigen::VectorXd& joint_upper() const override { return upper_; }
  const Eigen::VectorXd& joint_effort() const override { return effort_; }
  const Eigen::VectorXd& joint_velocity_limit() const override { return velocity_; }
  double total_mass() const override { return total_mass_; }
  Eigen::VectorXd generalized_velocity() const override;
  Eigen::VectorXd joint_q() const override;
  Eigen::VectorXd joint_qd() const override;
  FrameId FindFrame(const std::string& frame) const override;
  void CalcMassMatrix(Eigen::MatrixXd& H) const override;
  void CalcBias(Eigen::VectorXd& c) const override;
  Eigen::Vector3d CalcPointPosition(FrameId f, const Eigen::Vector3d& p_F) const override;
  void CalcPointJacobian(FrameId f, const Eigen::Vector3d& p_F,
                         Eigen::Ref<Eigen::MatrixXd> J) const override;
  Eigen::Vector3d CalcPointJdotV(FrameId f, const Eigen::Vector3d& p_F) const override;
  Eigen::Matrix3d CalcFrameRotation(FrameId f) const override;
  Eigen::Vector3d Com() const override;
  void CalcComJacobian(Eigen::Ref<Eigen::MatrixXd> J) const override;
  Eigen::Vector3d ComJdotV() const override;
  Eigen::Vector3d RelativePointPositionAt(const Eigen::VectorXd& joint_q, const std::string& frame,
                                          const Eigen::Vector3d& p_F,
                                          const std::string& reference) const override;

 private:
  struct FrameRef {
    SimTK::MobilizedBodyIndex mobod;
    SimTK::Transform X_BF;
  };
  const FrameRef& Frame(FrameId f) const { return frames_[static_cast<size_t>(f.index)]; }
  const FrameRef& Frame(const std::string& name) const { return Frame(RequireFrame(name)); }

  const SimTK::SimbodyMatterSubsystem& matter_;
  const SimTK::State* state_ = nullptr;
  mutable SimTK::State scratch_;  // RelativePointPositionAt's configuration.
  std::vector<SimTK::MobilizedBodyIndex> mobods_;        // Per robot body.
  std::vector<SimTK::MobilizedBodyIndex> joint_mobods_;  // Per joint.
  std::vector<std::string> joint_names_;
  std::vector<FrameRef> frames_;            // By FrameId.
  std::map<std::string, int> frame_index_;  // Name → FrameId::index.
  // Scratch storage of the queries: sized at the first call, reused (no allocation per tick).
  mutable SimTK::Matrix M_, J_;
  mutable SimTK::Vector residual_, row_;
  mutable SimTK::Vector_<SimTK::SpatialVec> body_forces_;
  mutable std::vector<double> body_masses_;
  mutable std::vector<SimTK::Vec3> body_com_W_;
  Eigen::VectorXd lower_, upper_, effort_, velocity_;
  double total_mass_ = 0;
  double gravity_ = 9.81;
  bool fixed_base_ = false;
};

}  // namespace ukemi
