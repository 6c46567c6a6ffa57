#include "controller/tasks/tasks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/model/robot_model.h"

namespace ukemi::tasks {

double Task::kv() const { return damping >= 0 ? damping : 2 * std::sqrt(stiffness); }

Eigen::VectorXd Task::DesiredAcceleration(const TaskTerms& t, const Eigen::VectorXd& v) const {
  // Eq. 3.1: J q̈ + J̇ q̇ = k_p ϑ + k_v (ẋ* − J q̇) + ẍ*.
  Eigen::VectorXd a = stiffness * t.error - kv() * (t.J * v) - t.JdotV;
  if (t.target_velocity.size() == a.size()) a += kv() * t.target_velocity;
  if (t.target_acceleration.size() == a.size()) a += t.target_acceleration;
  return a;
}

PostureTask::PostureTask(const RobotModel& model, Eigen::VectorXd target)
    : target_(std::move(target)) {
  if (target_.size() != model.num_joints())
    throw std::invalid_argument("PostureTask: one target per joint");
}

TaskTerms PostureTask::Evaluate(const RobotModel& model) const {
  TaskTerms t;
  const int n = model.num_joints();
  t.J = Eigen::MatrixXd::Zero(n, model.nv());
  t.J.rightCols(n).setIdentity();
  t.JdotV = Eigen::VectorXd::Zero(n);
  if (q_ref_.size() == n && qd_ref_.size() == n) {
    // Eq. 3.1 on the references: k_p (q* − q_ref) + k_v (ẋ* − q̇) with ẋ* = q̇ − q̇_ref.
    t.error = target_ - q_ref_;
    t.target_velocity = model.joint_qd() - qd_ref_;
  } else {
    t.error = target_ - model.joint_q();
  }
  return t;
}

TaskTerms ComTask::Evaluate(const RobotModel& model) const {
  TaskTerms t{target_ - model.Com(), model.ComJacobian(), model.ComJdotV(), {}, {}};
  if (!velocity_.isZero() || !acceleration_.isZero()) {
    t.target_velocity = velocity_;
    t.target_acceleration = acceleration_;
  }
  return t;
}

PositionTask::PositionTask(std::string frame, Eigen::Vector3d point, Eigen::MatrixXd axes,
                           Eigen::Vector3d target)
    : frame_(std::move(frame)), point_(point), axes_(std::move(axes)), target_(target) {
  if (axes_.cols() != 3) throw std::invalid_argument("PositionTask: axes are k x 3");
}

TaskTerms PositionTask::Evaluate(const RobotModel& model) const {
  TaskTerms t;
  t.error = axes_ * (target_ - model.PointPosition(frame_, point_));
  t.J = axes_ * model.PointJacobian(frame_, point_);
  t.JdotV = axes_ * model.PointJdotV(frame_, point_);
  return t;
}

VectorOrientationTask::VectorOrientationTask(std::string frame, Eigen::Vector3d body_vector,
                                             Eigen::Vector3d target)
    : frame_(std::move(frame)),
      body_vector_(body_vector.normalized()),
      target_(target.normalized()) {}

TaskTerms VectorOrientationTask::Evaluate(const RobotModel& model) const {
  // Eq. 3.2: ϑ = u* − R_WB u_b. Eq. 3.3–3.4: u̇ = ω × u = −(u×) J_ang q̇ and its derivative.
  // R_WB u_b is the difference of two points of the body, p(u_b) − p(0), so its Jacobian and
  // J̇q̇ are those of the two points' difference: the same quantities as Eq. 3.3 and 3.4 (the
  // point terms ω × (ω × u) and a_ang × u appear through the points' own J̇q̇), computed with the
  // model's point Jacobians only.
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  TaskTerms t;
  t.error = target_ - model.FrameRotation(frame_) * body_vector_;
  t.J = model.PointJacobian(frame_, body_vector_) - model.PointJacobian(frame_, zero);
  t.JdotV = model.PointJdotV(frame_, body_vector_) - model.PointJdotV(frame_, zero);
  return t;
}

DirectionTask::DirectionTask(std::string frame_a, Eigen::Vector3d point_a, std::string frame_b,
                             Eigen::Vector3d point_b, Eigen::Vector3d target)
    : frame_a_(std::move(frame_a)),
      frame_b_(std::move(frame_b)),
      point_a_(point_a),
      point_b_(point_b),
      target_(target.normalized()) {}

Eigen::Vector3d DirectionTask::Current(const RobotModel& model) const {
  return (model.PointPosition(frame_b_, point_b_) - model.PointPosition(frame_a_, point_a_))
      .normalized();
}

TaskTerms DirectionTask::Evaluate(const RobotModel& model) const {
  // Eq. 3.2 on u = d/‖d‖; its derivatives as in the class comment (Eq. 3.3–3.4's role).
  const Eigen::Vector3d d =
      model.PointPosition(frame_b_, point_b_) - model.PointPosition(frame_a_, point_a_);
  const double L = std::max(d.norm(), 1e-9);
  const Eigen::Vector3d u = d / L;
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - u * u.transpose();
  const Eigen::MatrixXd Jd =
      model.PointJacobian(frame_b_, point_b_) - model.PointJacobian(frame_a_, point_a_);
  const Eigen::Vector3d dd = Jd * model.generalized_velocity();
  const Eigen::Vector3d ddd_v =
      model.PointJdotV(frame_b_, point_b_) - model.PointJdotV(frame_a_, point_a_);
  const Eigen::Vector3d ud = P * dd / L;
  TaskTerms t;
  t.error = target_ - u;
  t.J = P * Jd / L;
  t.JdotV = P * ddd_v / L - (ud * u.transpose() + u * ud.transpose()) * dd / L - ud * u.dot(dd) / L;
  return t;
}

TaskTerms RelativeDistanceTask::Evaluate(const RobotModel& model) const {
  // Eq. 3.6: ϑ_rd = d_1·u_1 − d_2·u_2 is driven to 0 (error = 0 − ϑ_rd); Eq. 3.7: Ĵ = u_1ᵀJ_1 −
  // u_2ᵀJ_2; Eq. 3.8: J̇q̇ = u_1ᵀ J̇_1q̇ − u_2ᵀ J̇_2q̇ (fixed, planar surfaces).
  const Eigen::Vector3d d1 = model.PointPosition(a_.frame, a_.point) - a_.surface_point;
  const Eigen::Vector3d d2 = model.PointPosition(b_.frame, b_.point) - b_.surface_point;
  TaskTerms t;
  t.error = Eigen::VectorXd::Constant(1, -(d1.dot(a_.surface_normal) - d2.dot(b_.surface_normal)));
  t.J = a_.surface_normal.transpose() * model.PointJacobian(a_.frame, a_.point) -
        b_.surface_normal.transpose() * model.PointJacobian(b_.frame, b_.point);
  t.JdotV =
      Eigen::VectorXd::Constant(1, a_.surface_normal.dot(model.PointJdotV(a_.frame, a_.point)) -
                                       b_.surface_normal.dot(model.PointJdotV(b_.frame, b_.point)));
  return t;
}

}  // namespace ukemi::tasks
