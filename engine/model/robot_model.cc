#include "engine/model/robot_model.h"

#include <stdexcept>

namespace ukemi {

FrameId RobotModel::RequireFrame(const std::string& frame) const {
  const FrameId f = FindFrame(frame);
  if (!f.valid()) throw std::invalid_argument("RobotModel: unknown frame '" + frame + "'");
  return f;
}

Eigen::MatrixXd RobotModel::MassMatrix() const {
  Eigen::MatrixXd H;
  CalcMassMatrix(H);
  return H;
}

Eigen::VectorXd RobotModel::Bias() const {
  Eigen::VectorXd c;
  CalcBias(c);
  return c;
}

Eigen::Vector3d RobotModel::PointPosition(const std::string& frame,
                                          const Eigen::Vector3d& p_F) const {
  return CalcPointPosition(RequireFrame(frame), p_F);
}

Eigen::MatrixXd RobotModel::PointJacobian(const std::string& frame,
                                          const Eigen::Vector3d& p_F) const {
  Eigen::MatrixXd J(3, nv());
  CalcPointJacobian(RequireFrame(frame), p_F, J);
  return J;
}

Eigen::Vector3d RobotModel::PointJdotV(const std::string& frame, const Eigen::Vector3d& p_F) const {
  return CalcPointJdotV(RequireFrame(frame), p_F);
}

Eigen::Matrix3d RobotModel::FrameRotation(const std::string& frame) const {
  return CalcFrameRotation(RequireFrame(frame));
}

Eigen::MatrixXd RobotModel::ComJacobian() const {
  Eigen::MatrixXd J(3, nv());
  CalcComJacobian(J);
  return J;
}

}  // namespace ukemi
