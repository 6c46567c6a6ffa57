#include "controller/tasks/tasks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/model/robot_model.h"

namespace ukemi::tasks {

double Task::kv() const { return damping >= 0 ? damping : 2 * std::sqrt(stiffness); }

FrameId FrameCache::Resolve(const RobotModel& model, const std::string& name) const {
  if (model_ != &model || name_ != name) {
    id_ = model.RequireFrame(name);
    model_ = &model;
    name_ = name;
  }
  return id_;
}

namespace {

/// Sizes `t` for a task of m rows on nv speeds; no allocation when it already has them.
void Size(TaskTerms& t, Eigen::Index m, Eigen::Index nv) {
  t.error.resize(m);
  t.J.resize(m, nv);
  t.JdotV.resize(m);
}

/// A set point: no trajectory feed-forward.
void NoTrajectory(TaskTerms& t) {
  t.target_velocity.resize(0);
  t.target_acceleration.resize(0);
}

}  // namespace

void Task::DesiredAcceleration(const TaskTerms& t, const Eigen::VectorXd& v,
                               Eigen::VectorXd& a) const {
  // Eq. 3.1: J q̈ + J̇ q̇ = k_p ϑ + k_v (ẋ* − J q̇) + ẍ*. The product first, into `a` itself, so
  // that no temporary is allocated.
  a.noalias() = t.J * v;
  a = stiffness * t.error - kv() * a - t.JdotV;  // Coefficient-wise: `a` may appear on both sides.
  if (t.target_velocity.size() == a.size()) a += kv() * t.target_velocity;
  if (t.target_acceleration.size() == a.size()) a += t.target_acceleration;
}

PostureTask::PostureTask(const RobotModel& model, Eigen::VectorXd target)
    : target_(std::move(target)) {
  if (target_.size() != model.num_joints())
    throw std::invalid_argument("PostureTask: one target per joint");
}

void PostureTask::EvaluateInto(const RobotModel& model, TaskTerms& t) const {
  const int n = model.num_joints();
  Size(t, n, model.nv());
  t.J.setZero();
  t.J.rightCols(n).setIdentity();
  t.JdotV.setZero();
  if (q_ref_.size() == n && qd_ref_.size() == n) {
    // Eq. 3.1 on the references: k_p (q* − q_ref) + k_v (ẋ* − q̇) with ẋ* = q̇ − q̇_ref.
    t.error = target_ - q_ref_;
    t.target_velocity.resize(n);
    t.target_velocity = model.joint_qd() - qd_ref_;
    t.target_acceleration.resize(0);
  } else {
    t.error = target_ - model.joint_q();
    NoTrajectory(t);
  }
}

void ComTask::EvaluateInto(const RobotModel& model, TaskTerms& t) const {
  Size(t, 3, model.nv());
  t.error = target_ - model.Com();
  model.CalcComJacobian(t.J);
  t.JdotV = model.ComJdotV();
  if (!velocity_.isZero() || !acceleration_.isZero()) {
    t.target_velocity.resize(3);
    t.target_acceleration.resize(3);
    t.target_velocity = velocity_;
    t.target_acceleration = acceleration_;
  } else {
    NoTrajectory(t);
  }
}

PositionTask::PositionTask(std::string frame, Eigen::Vector3d point, Eigen::MatrixXd axes,
                           Eigen::Vector3d target)
    : frame_(std::move(frame)), point_(point), axes_(std::move(axes)), target_(target) {
  if (axes_.cols() != 3) throw std::invalid_argument("PositionTask: axes are k x 3");
}

void PositionTask::EvaluateInto(const RobotModel& model, TaskTerms& t) const {
  const FrameId f = frame_id_.Resolve(model, frame_);
  Size(t, axes_.rows(), model.nv());
  J1_.resize(3, model.nv());
  model.CalcPointJacobian(f, point_, J1_);
  t.error.noalias() = axes_ * (target_ - model.CalcPointPosition(f, point_));
  t.J.noalias() = axes_ * J1_;
  t.JdotV.noalias() = axes_ * model.CalcPointJdotV(f, point_);
  NoTrajectory(t);
}

VectorOrientationTask::VectorOrientationTask(std::string frame, Eigen::Vector3d body_vector,
                                             Eigen::Vector3d target)
    : frame_(std::move(frame)),
      body_vector_(body_vector.normalized()),
      target_(target.normalized()) {}

void VectorOrientationTask::EvaluateInto(const RobotModel& model, TaskTerms& t) const {
  // Eq. 3.2: ϑ = u* − R_WB u_b. Eq. 3.3–3.4: u̇ = ω × u = −(u×) J_ang q̇ and its derivative.
  // R_WB u_b is the difference of two points of the body, p(u_b) − p(0), so its Jacobian and
  // J̇q̇ are those of the two points' difference: the same quantities as Eq. 3.3 and 3.4 (the
  // point terms ω × (ω × u) and a_ang × u appear through the points' own J̇q̇), computed with the
  // model's point Jacobians only.
  const FrameId f = frame_id_.Resolve(model, frame_);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  Size(t, 3, model.nv());
  J1_.resize(3, model.nv());
  J2_.resize(3, model.nv());
  model.CalcPointJacobian(f, body_vector_, J1_);
  model.CalcPointJacobian(f, zero, J2_);
  t.error = target_ - model.CalcFrameRotation(f) * body_vector_;
  t.J = J1_ - J2_;
  t.JdotV = model.CalcPointJdotV(f, body_vector_) - model.CalcPointJdotV(f, zero);
  NoTrajectory(t);
}

DirectionTask::DirectionTask(std::string frame_a, Eigen::Vector3d point_a, std::string frame_b,
                             Eigen::Vector3d point_b, Eigen::Vector3d target)
    : frame_a_(std::move(frame_a)),
      frame_b_(std::move(frame_b)),
      point_a_(point_a),
      point_b_(point_b),
      target_(target.normalized()) {}

Eigen::Vector3d DirectionTask::Current(const RobotModel& model) const {
  return (model.CalcPointPosition(frame_b_id_.Resolve(model, frame_b_), point_b_) -
          model.CalcPointPosition(frame_a_id_.Resolve(model, frame_a_), point_a_))
      .normalized();
}

void DirectionTask::EvaluateInto(const RobotModel& model, TaskTerms& t) const {
  // Eq. 3.2 on u = d/‖d‖; its derivatives as in the class comment (Eq. 3.3–3.4's role).
  const FrameId fa = frame_a_id_.Resolve(model, frame_a_);
  const FrameId fb = frame_b_id_.Resolve(model, frame_b_);
  const Eigen::Vector3d d =
      model.CalcPointPosition(fb, point_b_) - model.CalcPointPosition(fa, point_a_);
  const double L = std::max(d.norm(), 1e-9);
  const Eigen::Vector3d u = d / L;
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - u * u.transpose();
  J1_.resize(3, model.nv());
  J2_.resize(3, model.nv());
  model.CalcPointJacobian(fb, point_b_, J1_);
  model.CalcPointJacobian(fa, point_a_, J2_);
  Jd_ = J1_ - J2_;
  const Eigen::Vector3d dd = Jd_ * model.generalized_velocity();
  const Eigen::Vector3d ddd_v =
      model.CalcPointJdotV(fb, point_b_) - model.CalcPointJdotV(fa, point_a_);
  const Eigen::Vector3d ud = P * dd / L;
  Size(t, 3, model.nv());
  t.error = target_ - u;
  t.J.noalias() = P * Jd_;
  t.J /= L;
  t.JdotV = P * ddd_v / L - (ud * u.transpose() + u * ud.transpose()) * dd / L - ud * u.dot(dd) / L;
  NoTrajectory(t);
}

void RelativeDistanceTask::EvaluateInto(const RobotModel& model, TaskTerms& t) const {
  // Eq. 3.6: ϑ_rd = d_1·u_1 − d_2·u_2 is driven to 0 (error = 0 − ϑ_rd); Eq. 3.7: Ĵ = u_1ᵀJ_1 −
  // u_2ᵀJ_2; Eq. 3.8: J̇q̇ = u_1ᵀ J̇_1q̇ − u_2ᵀ J̇_2q̇ (fixed, planar surfaces).
  const FrameId fa = a_id_.Resolve(model, a_.frame);
  const FrameId fb = b_id_.Resolve(model, b_.frame);
  const Eigen::Vector3d d1 = model.CalcPointPosition(fa, a_.point) - a_.surface_point;
  const Eigen::Vector3d d2 = model.CalcPointPosition(fb, b_.point) - b_.surface_point;
  J1_.resize(3, model.nv());
  J2_.resize(3, model.nv());
  model.CalcPointJacobian(fa, a_.point, J1_);
  model.CalcPointJacobian(fb, b_.point, J2_);
  Size(t, 1, model.nv());
  t.error(0) = -(d1.dot(a_.surface_normal) - d2.dot(b_.surface_normal));
  t.J.noalias() = a_.surface_normal.transpose() * J1_;
  t.J.noalias() -= b_.surface_normal.transpose() * J2_;
  t.JdotV(0) = a_.surface_normal.dot(model.CalcPointJdotV(fa, a_.point)) -
               b_.surface_normal.dot(model.CalcPointJdotV(fb, b_.point));
  NoTrajectory(t);
}

}  // namespace ukemi::tasks
