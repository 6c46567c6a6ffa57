#pragma once
// A RobotModel from a RobotDescription's kinematics and inertias alone, without Simbody, for the
// controller's tests: forward kinematics, point Jacobians and J̇v, the CoM and its Jacobian, and
// the mass matrix and bias of Eq. 1.1 (H = Σ_b J_bᵀ M_b J_b, the composite-rigid-body sum body by
// body; c from the bodies' velocity-product accelerations and gravity, the recursive
// Newton-Euler accelerations with v̇ = 0). The coordinates are SimbodyRobotModel's
// (engine/model/robot_model.h): a floating base's v is its angular velocity then the linear
// velocity of its origin, both in the world frame, then one per joint in body order.
// kinematic_robot_model_test.cc checks it against the Simbody model at a few states.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/robot/robot_description.h"

namespace ukemi::test {

class KinematicRobotModel final : public RobotModel {
 public:
  /// `gravity` [m/s²] along −z; `effort_scale` as RobotSpec's. With `armature`, each joint's
  /// armature is added to its diagonal of H. The state is the zero state (base at the origin).
  explicit KinematicRobotModel(RobotDescription robot, double gravity = 9.81,
                               double effort_scale = 1.0, bool armature = true);

  /// The base's pose in the world (ignored for a fixed base), the joints' q (num_joints) and
  /// every generalized speed v (nv).
  void SetState(const Pose& X_WBase, const Eigen::VectorXd& joint_q, const Eigen::VectorXd& v);
  /// The base's pose in the world.
  const Pose& base_pose() const { return X_W_[0]; }
  const RobotDescription& description() const { return robot_; }

  int nv() const override { return nv_; }
  int num_joints() const override { return static_cast<int>(joint_names_.size()); }
  int joint_velocity_offset() const override { return offset_; }
  const std::vector<std::string>& joint_names() const override { return joint_names_; }
  const Eigen::VectorXd& joint_lower() const override { return lower_; }
  const Eigen::VectorXd& joint_upper() const override { return upper_; }
  const Eigen::VectorXd& joint_effort() const override { return effort_; }
  const Eigen::VectorXd& joint_velocity_limit() const override { return velocity_; }
  double total_mass() const override { return total_mass_; }
  const Eigen::VectorXd& generalized_velocity() const override { return v_; }
  const Eigen::VectorXd& joint_q() const override { return q_; }
  const Eigen::VectorXd& joint_qd() const override { return qd_; }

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
  /// Each body's pose in the world at (X_WBase, q).
  void Kinematics(const Pose& X_WBase, const Eigen::VectorXd& q, std::vector<Pose>& X_W) const;
  /// Translational Jacobian of the world point p_W fixed on body b (3 × nv) into J.
  void BodyPointJacobian(int b, const Eigen::Vector3d& p_W, Eigen::Ref<Eigen::MatrixXd> J) const;
  /// Angular Jacobian of body b (3 × nv) into J.
  void BodyAngularJacobian(int b, Eigen::Ref<Eigen::MatrixXd> J) const;
  /// Acceleration of the world point p_W fixed on body b at v̇ = 0.
  Eigen::Vector3d BodyPointBias(int b, const Eigen::Vector3d& p_W) const;
  const NamedFrame& Frame(FrameId f) const;

  RobotDescription robot_;
  double gravity_;
  bool armature_;
  int nv_ = 0, offset_ = 0;
  std::vector<std::string> joint_names_;
  std::vector<int> joint_of_body_;  ///< Index among the joints; −1: free, weld.
  Eigen::VectorXd lower_, upper_, effort_, velocity_;
  double total_mass_ = 0;
  std::vector<NamedFrame> frames_;
  std::map<std::string, int> frame_index_;

  // The state, and what it gives per body (world frame).
  Eigen::VectorXd q_, v_, qd_;
  std::vector<Pose> X_W_;
  std::vector<Eigen::Vector3d> w_, v_origin_, alpha_, a_origin_;  ///< ω, v, and v̇ = 0 biases.
};

}  // namespace ukemi::test
