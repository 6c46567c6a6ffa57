#pragma once
// Set-point tasks of the whole-body QP (thesis §3.2, Eq. 3.1):
//
//   E = ½ ‖ S (J q̈ + J̇q̇ − (k_p ϑ − k_v J q̇)) ‖²
//
// with ϑ = target − current the task error (the thesis's sign, Eq. 3.2), so that ϑ̇ = −J q̇ and
// the task asks for ϑ̈ + k_v ϑ̇ + k_p ϑ = 0 — Eq. 3.1 written with ϑ̇ and ϑ̈ replaced by their
// expressions in q̇, q̈. Each task computes, at the model's current state, its error ϑ, its
// Jacobian J (m × nv) and J̇q̇ (m); the QP builder (controller/wbc) turns them into a cost.
// Velocities follow RobotModel's layout (base angular, base linear, joints).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/model/robot_model.h"

namespace ukemi::tasks {

/// What a task contributes at one state.
struct TaskTerms {
  Eigen::VectorXd error;  ///< ϑ = target − current (m).
  Eigen::MatrixXd J;      ///< m × nv.
  Eigen::VectorXd JdotV;  ///< J̇ q̇ (m).
  /// A trajectory task's reference velocity ẋ* and acceleration ẍ* (m each); empty: a set point
  /// (ẋ* = ẍ* = 0).
  Eigen::VectorXd target_velocity, target_acceleration;
};

/// A task's frame name resolved to a FrameId at its first evaluation on a model, and again only
/// if the model or the name changes: a tick looks up no name.
class FrameCache {
 public:
  /// The id of `name` on `model`; throws std::invalid_argument for a frame the model lacks.
  FrameId Resolve(const RobotModel& model, const std::string& name) const;

 private:
  mutable const RobotModel* model_ = nullptr;
  mutable std::string name_;  ///< The name `id_` was resolved for.
  mutable FrameId id_;
};

class Task {
 public:
  virtual ~Task() = default;
  virtual std::string name() const = 0;
  virtual int dim() const = 0;
  /// Error, Jacobian and J̇q̇ at the model's current state, into `t`. Its storage is kept: once
  /// `t` has the task's sizes, an evaluation allocates nothing (issue 26, point 6).
  void Evaluate(const RobotModel& model, TaskTerms& t) const { EvaluateInto(model, t); }
  /// The same into new storage (allocates; for set-up code and tests).
  TaskTerms Evaluate(const RobotModel& model) const {
    TaskTerms t;
    EvaluateInto(model, t);
    return t;
  }

  double weight = 1;      ///< w_k in Σ w_k E_k.
  double stiffness = 10;  ///< k_p [1/s²].
  double damping = -1;    ///< k_v [1/s]; < 0: critical, 2√k_p.
  /// Per-row weights (the selection matrix S of Eq. 3.1 when 0/1); empty: all 1.
  Eigen::VectorXd dim_weight;
  double kv() const;
  /// The acceleration the task asks of J q̈ at generalized velocity v (Eq. 3.1, with the
  /// trajectory's feed-forward when it has one): ẍ* + k_p ϑ + k_v (ẋ* − J v) − J̇ q̇, into `a`
  /// (no allocation once `a` has the task's size).
  void DesiredAcceleration(const TaskTerms& t, const Eigen::VectorXd& v, Eigen::VectorXd& a) const;
  Eigen::VectorXd DesiredAcceleration(const TaskTerms& t, const Eigen::VectorXd& v) const {
    Eigen::VectorXd a;
    DesiredAcceleration(t, v, a);
    return a;
  }

 protected:
  virtual void EvaluateInto(const RobotModel& model, TaskTerms& t) const = 0;
  /// The point Jacobians' work space (3 × nv each), kept between evaluations.
  mutable Eigen::MatrixXd J1_, J2_;
};

/// Joint posture: ϑ = q* − q over the joints (J selects the joint columns; J̇q̇ = 0).
class PostureTask final : public Task {
 public:
  PostureTask(const RobotModel& model, Eigen::VectorXd target);
  std::string name() const override { return "posture"; }
  int dim() const override { return static_cast<int>(target_.size()); }
  const Eigen::VectorXd& target() const { return target_; }
  void set_target(Eigen::VectorXd q) { target_ = std::move(q); }
  void set_target(int joint, double q) { target_(joint) = q; }
  /// Acts on the controller's reference state (q_ref, q̇_ref) instead of the measured one:
  /// ϑ = q* − q_ref and a damping on q̇_ref. A position-controlled robot in contact cannot follow
  /// every reference its QP integrates; a task on the measured joints does not see that drift,
  /// one on the references does and bounds it. Empty vectors: the measured state (default).
  void set_reference_state(Eigen::VectorXd q_ref, Eigen::VectorXd qd_ref) {
    q_ref_ = std::move(q_ref);
    qd_ref_ = std::move(qd_ref);
  }

 private:
  void EvaluateInto(const RobotModel& model, TaskTerms& t) const override;
  Eigen::VectorXd target_, q_ref_, qd_ref_;
};

/// Center of mass: ϑ = c* − c (world); a set point, or a trajectory (c*, ċ*, c̈*) such as the
/// preview's (Eq. 4.31, chapter 4).
class ComTask final : public Task {
 public:
  explicit ComTask(Eigen::Vector3d target) : target_(target) {}
  std::string name() const override { return "com"; }
  int dim() const override { return 3; }
  /// A set point (clears the trajectory's velocity and acceleration).
  void set_target(const Eigen::Vector3d& c) {
    target_ = c;
    velocity_.setZero();
    acceleration_.setZero();
  }
  void set_trajectory(const Eigen::Vector3d& c, const Eigen::Vector3d& cd,
                      const Eigen::Vector3d& cdd) {
    target_ = c;
    velocity_ = cd;
    acceleration_ = cdd;
  }
  const Eigen::Vector3d& target() const { return target_; }

 private:
  void EvaluateInto(const RobotModel& model, TaskTerms& t) const override;
  Eigen::Vector3d target_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero(), acceleration_ = Eigen::Vector3d::Zero();
};

/// End-effector position of a point of a frame along chosen world axes (the rows of `axes`, e.g.
/// the in-plane axes u, v of a surface so that only x/y in the surface frame are controlled,
/// §3.2.2): ϑ = axes (p* − p).
class PositionTask final : public Task {
 public:
  PositionTask(std::string frame, Eigen::Vector3d point, Eigen::MatrixXd axes,
               Eigen::Vector3d target);
  std::string name() const override { return "position:" + frame_; }
  int dim() const override { return static_cast<int>(axes_.rows()); }
  void set_target(const Eigen::Vector3d& p) { target_ = p; }
  void set_axes(Eigen::MatrixXd axes) { axes_ = std::move(axes); }
  const std::string& frame() const { return frame_; }
  const Eigen::Vector3d& point() const { return point_; }

 private:
  void EvaluateInto(const RobotModel& model, TaskTerms& t) const override;
  std::string frame_;
  FrameCache frame_id_;
  Eigen::Vector3d point_;
  Eigen::MatrixXd axes_;  ///< k × 3, orthonormal rows.
  Eigen::Vector3d target_;
};

/// Vector orientation (Eq. 3.2–3.4): a unit vector u_b fixed in a body frame aligned with a
/// world target: ϑ = u* − R_WB u_b.
class VectorOrientationTask final : public Task {
 public:
  VectorOrientationTask(std::string frame, Eigen::Vector3d body_vector, Eigen::Vector3d target);
  std::string name() const override { return "vector_orientation:" + frame_; }
  int dim() const override { return 3; }
  void set_target(const Eigen::Vector3d& u) { target_ = u.normalized(); }
  void set_body_vector(const Eigen::Vector3d& u) { body_vector_ = u.normalized(); }
  const Eigen::Vector3d& target() const { return target_; }

 private:
  void EvaluateInto(const RobotModel& model, TaskTerms& t) const override;
  std::string frame_;
  FrameCache frame_id_;
  Eigen::Vector3d body_vector_, target_;
};

/// Direction between two robot points (Eq. 3.2 with the vector from point a of frame A to point
/// b of frame B, normalized, in place of a body-fixed vector): ϑ = u* − d/‖d‖, d = p_b − p_a.
/// Used for the arm's shoulder-to-wrist direction that sets the shoulder angle δ of Fig. 2.4 /
/// Fig. 2.6 whatever the elbow's bend. With u = d/‖d‖ and P = I − uuᵀ:
///   u̇ = P ḋ / ‖d‖,   ü = P d̈ / ‖d‖ − (u̇uᵀ + uu̇ᵀ) ḋ / ‖d‖ − u̇ (uᵀḋ) / ‖d‖,
/// so J = P (J_b − J_a) / ‖d‖ and J̇q̇ is ü at q̈ = 0 (d̈ = J̇_b q̇ − J̇_a q̇).
class DirectionTask final : public Task {
 public:
  DirectionTask(std::string frame_a, Eigen::Vector3d point_a, std::string frame_b,
                Eigen::Vector3d point_b, Eigen::Vector3d target);
  std::string name() const override { return "direction:" + frame_a_ + "/" + frame_b_; }
  int dim() const override { return 3; }
  void set_target(const Eigen::Vector3d& u) { target_ = u.normalized(); }
  const Eigen::Vector3d& target() const { return target_; }
  /// The current direction d/‖d‖ (world).
  Eigen::Vector3d Current(const RobotModel& model) const;

 private:
  void EvaluateInto(const RobotModel& model, TaskTerms& t) const override;
  std::string frame_a_, frame_b_;
  FrameCache frame_a_id_, frame_b_id_;
  Eigen::Vector3d point_a_, point_b_, target_;
  mutable Eigen::MatrixXd Jd_;  ///< J_b − J_a (3 × nv), kept.
};

/// Relative distance (Eq. 3.5–3.8): two robot points p_1, p_2 and two fixed surfaces (a point
/// s_i and a unit normal u_i each); ϑ = 0 − (d_1·u_1 − d_2·u_2), d_i = p_i − s_i, so that the two
/// bodies come to their surfaces together.
class RelativeDistanceTask final : public Task {
 public:
  struct Side {
    std::string frame;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< In the frame.
    Eigen::Vector3d surface_point = Eigen::Vector3d::Zero();
    Eigen::Vector3d surface_normal = Eigen::Vector3d::UnitZ();
  };
  RelativeDistanceTask(Side first, Side second) : a_(std::move(first)), b_(std::move(second)) {}
  std::string name() const override { return "relative_distance:" + a_.frame + "/" + b_.frame; }
  int dim() const override { return 1; }
  Side& first() { return a_; }
  Side& second() { return b_; }

 private:
  void EvaluateInto(const RobotModel& model, TaskTerms& t) const override;
  Side a_, b_;
  FrameCache a_id_, b_id_;
};

}  // namespace ukemi::tasks
