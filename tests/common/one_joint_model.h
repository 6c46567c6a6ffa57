#pragma once
// A one-joint RobotModel with a fixed base, for QP tests whose answer has a closed form:
// inertia I, bias c (gravity), limits [−3, 3] rad, no contacts.
#include <string>
#include <vector>

#include "engine/model/robot_model.h"

namespace ukemi::test {

class OneJointModel final : public RobotModel {
 public:
  OneJointModel(double inertia, double bias, double q, double qd, double effort)
      : inertia_(inertia),
        bias_(bias),
        q_(Eigen::VectorXd::Constant(1, q)),
        qd_(Eigen::VectorXd::Constant(1, qd)),
        lower_(Eigen::VectorXd::Constant(1, -3)),
        upper_(Eigen::VectorXd::Constant(1, 3)),
        effort_(Eigen::VectorXd::Constant(1, effort)),
        vmax_(Eigen::VectorXd::Constant(1, 10)) {}
  int nv() const override { return 1; }
  int num_joints() const override { return 1; }
  int joint_velocity_offset() const override { return 0; }
  const std::vector<std::string>& joint_names() const override { return names_; }
  const Eigen::VectorXd& joint_lower() const override { return lower_; }
  const Eigen::VectorXd& joint_upper() const override { return upper_; }
  const Eigen::VectorXd& joint_effort() const override { return effort_; }
  const Eigen::VectorXd& joint_velocity_limit() const override { return vmax_; }
  double total_mass() const override { return 1; }
  const Eigen::VectorXd& generalized_velocity() const override { return qd_; }
  const Eigen::VectorXd& joint_q() const override { return q_; }
  const Eigen::VectorXd& joint_qd() const override { return qd_; }
  void CalcMassMatrix(Eigen::MatrixXd& H) const override { H.setConstant(1, 1, inertia_); }
  void CalcBias(Eigen::VectorXd& c) const override { c.setConstant(1, bias_); }
  FrameId FindFrame(const std::string&) const override { return {}; }
  Eigen::Vector3d CalcPointPosition(FrameId, const Eigen::Vector3d& p) const override { return p; }
  void CalcPointJacobian(FrameId, const Eigen::Vector3d&,
                         Eigen::Ref<Eigen::MatrixXd> J) const override {
    J.setZero();
  }
  Eigen::Vector3d CalcPointJdotV(FrameId, const Eigen::Vector3d&) const override {
    return Eigen::Vector3d::Zero();
  }
  Eigen::Matrix3d CalcFrameRotation(FrameId) const override { return Eigen::Matrix3d::Identity(); }
  Eigen::Vector3d Com() const override { return Eigen::Vector3d::Zero(); }
  void CalcComJacobian(Eigen::Ref<Eigen::MatrixXd> J) const override { J.setZero(); }
  Eigen::Vector3d ComJdotV() const override { return Eigen::Vector3d::Zero(); }
  Eigen::Vector3d RelativePointPositionAt(const Eigen::VectorXd&, const std::string&,
                                          const Eigen::Vector3d& p,
                                          const std::string&) const override {
    return p;
  }

 private:
  double inertia_, bias_;
  Eigen::VectorXd q_, qd_, lower_, upper_, effort_, vmax_;
  std::vector<std::string> names_{"joint"};
};

}  // namespace ukemi::test
