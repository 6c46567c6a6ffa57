#pragma once
// The weighted whole-body QP of the pre-impact phase (thesis §3.2): decision vector
// x = (q̈, λ), λ ≥ 0 the weights of the linearized friction-cone generators of the supporting
// contacts; objective Σ_k w_k E_k (set-point tasks, Eq. 3.1) + w_λ‖λ‖²; constraints:
//   - equation of motion (Eq. 1.1 / 3.9): unactuated rows as equalities, joint rows as torque
//     limits  −τ̄ ≤ H_j q̈ + c_j − (JᵀGλ)_j ≤ τ̄;
//   - supporting contacts do not slide nor sink (Eq. 3.22 with v̲ = v̄ = 0 tangentially, v̲ = 0
//     along the normal: they may lift off);
//   - joint position limits as damped velocity constraints, joint velocity limits (bounds on q̈
//     consistent with each other; with `braking`, also with each joint's torque headroom);
//   - self-collision avoidance between capsules (damped distance constraint; below the safety
//     distance it only forbids getting closer, so it stays feasible).
// Builds a qp::QpProblem; solving is the caller's (any backend of controller/qp).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "controller/qp/qp.h"
#include "controller/tasks/tasks.h"

namespace ukemi {
class RobotModel;
}

namespace ukemi::wbc {

/// One supporting contact body and its contact points (world), all on one surface normal.
struct SupportContact {
  std::string frame;                      ///< The body (a RobotModel frame).
  std::vector<Eigen::Vector3d> points_W;  ///< Up to 3 representative points, world.
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
  double friction = 0.6;
  tasks::FrameCache frame_id{};  ///< `frame` resolved at the first build.
};

/// A capsule fixed on a body: the segment a–b (frame coordinates) swept by a sphere of radius r.
struct Capsule {
  std::string frame;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double radius = 0.05;
  tasks::FrameCache frame_id{};  ///< `frame` resolved at the first use.
};

struct CollisionPair {
  Capsule first, second;
};

struct WbcSettings {
  double dt = 0.005;             ///< Control period ΔT of Eq. 3.22 [s].
  double lambda_weight = 1e-3;   ///< w_λ.
  double regularization = 1e-6;  ///< On q̈ (keeps H positive definite).
  int generators = 4;            ///< Friction-cone generators per contact point.
  // Damped joint limits: inside `interaction` of a limit the speed toward it is bounded by
  // ξ (d − d_s)/(d_i − d_s), reaching 0 at `safety`.
  double limit_interaction = 0.1, limit_safety = 0.02, limit_damping = 0.5;  // [rad], [rad], ξ
  /// Per joint (size = joints; empty: the two scalars above for every joint), a band of its own.
  Eigen::VectorXd joint_limit_interaction, joint_limit_safety;
  /// Braking before a limit (not the thesis's; docs/controller.md "Braking before a limit"): the
  /// speed toward each limit is also at most √(2ā(d − d_i)), what braking at ā = ½(τ̄ − |c|)/H_jj
  /// stops at the band's edge, and no bound asks a joint to brake harder than 2ā.
  bool braking = false;
  /// > 0: the weight [s⁴/m²] of the no-sliding rows (Eq. 3.22) as a cost, for the caller to
  /// solve a problem they made infeasible again (qp::WithEqualitiesAsCost; the rows are the
  /// last num_equalities − (nv − joints) equalities), and then, if it still is, without its torque
  /// rows (the servos saturate); 0: not (WholeBodyStep).
  double no_slip_relax_weight = 0;
  // Damped self-collision: same law on capsule distances [m].
  double collision_interaction = 0.08, collision_safety = 0.02, collision_damping = 0.5;
  bool torque_limits = true;
};

/// The QP's layout and what decoding a solution needs.
struct WbcProblem {
  qp::QpProblem qp;
  int nv = 0, num_lambda = 0;
  int num_equalities = 0, num_inequalities = 0;
  int num_torque_rows = 0;  ///< The first inequalities: one torque row per joint of finite effort.
  std::vector<Eigen::Vector3d> generator_points;  ///< World point of each λ.
  std::vector<Eigen::Vector3d> generator_dirs;    ///< Unit force direction of each λ.
  /// The model quantities the rows were built from, for QPs that extend this one (the
  /// adaptive-gain QP, controller/gains): the mass matrix H (nv × nv), the bias c (nv) and JᵀG
  /// (nv × num_lambda), each generator's generalized force.
  Eigen::MatrixXd mass, generator_forces;
  Eigen::VectorXd bias;
};

class WholeBodyQp {
 public:
  explicit WholeBodyQp(WbcSettings settings) : settings_(settings) {}
  const WbcSettings& settings() const { return settings_; }

  /// The QP at the model's current state, into `out`: once `out` and this builder have seen a
  /// problem of the same sizes, a build allocates only where the contact set grows.
  void Build(const RobotModel& model, const std::vector<const tasks::Task*>& tasks,
             const std::vector<SupportContact>& contacts,
             const std::vector<CollisionPair>& collisions, WbcProblem& out) const;
  /// The same into a new problem.
  WbcProblem Build(const RobotModel& model, const std::vector<const tasks::Task*>& tasks,
                   const std::vector<SupportContact>& contacts,
                   const std::vector<CollisionPair>& collisions) const;

  /// Joint accelerations q̈ (num_joints) of a solution x.
  static Eigen::VectorXd JointAccelerations(const RobotModel& model, const WbcProblem& p,
                                            const Eigen::VectorXd& x);

 private:
  /// A task's terms and products, kept between builds (Build is not reentrant).
  struct TaskScratch {
    tasks::TaskTerms terms;
    Eigen::VectorXd a, w;
    Eigen::MatrixXd WJ;
  };
  WbcSettings settings_;
  mutable std::vector<TaskScratch> terms_;
  mutable std::vector<Eigen::MatrixXd> point_J_;  ///< Per contact point, 3 × nv.
  mutable std::vector<Eigen::Vector3d> point_Jdv_;
  mutable Eigen::MatrixXd Jc_, Jd_;
};

/// A world point in a frame's coordinates (for the frame's point Jacobians).
Eigen::Vector3d PointInFrame(const RobotModel& model, FrameId frame, const Eigen::Vector3d& p_W);
Eigen::Vector3d PointInFrame(const RobotModel& model, const std::string& frame,
                             const Eigen::Vector3d& p_W);

/// Two unit vectors t1, t2 with (t1, t2, n) a right-handed orthonormal basis (n unit).
void SurfaceTangents(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2);

/// Distance between two capsules at the model's state, and the closest points (world).
double CapsuleDistance(const RobotModel& model, const Capsule& a, const Capsule& b,
                       Eigen::Vector3d* p_a = nullptr, Eigen::Vector3d* p_b = nullptr);

}  // namespace ukemi::wbc
