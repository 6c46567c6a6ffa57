#pragma once
// Torque-limited contact-force polytope of one limb (thesis §4.1.1, Eq. 4.4–4.8, Fig. 4.1).
//
// The reduced model of a limb c (a hand: shoulder, elbow, wrist joints; a foot: the leg joints)
// with its contact point at rest (Eq. 4.5), the rest of the robot decoupled (§4.1.1, "F_c only
// affects the part of the dynamics in {c, 0}"): the limb is a fixed-base manipulator on its
// root. We take
//   H_c  the limb's diagonal block of H (rows AND columns of its joints): Eq. 4.4 with the
//        accelerations of the base and the other limbs set to zero, their coupling terms
//        H_{c,0} q̈_0 dropped. (The rows alone, H_c q̈ over all of q̈, would not give a square,
//        invertible H_c as Eq. 4.6 needs.)
//   c_c  the limb's rows of the bias c (gravity, Coriolis at the current full velocity),
//   J_c  the limb's columns of the point's Jacobian (the "reduced" Jacobian of Eq. 4.3),
//   J̇_c q̇ the point's full J̇v: its acceleration at v̇ = 0, consistent with the frozen base.
// From H_c q̈ + c_c = J_cᵀ F + τ (4.4) and J_c q̈ + J̇_c q̇ = 0 (4.5):
//   q̈ = H_c⁻¹ (J_cᵀ F + τ − c_c),  J_c H_c⁻¹ J_cᵀ F = J_c H_c⁻¹ (c_c − τ) − J̇_c q̇, so
//   F = C_c τ + d_c, Λ_c = (J_c H_c⁻¹ J_cᵀ)⁻¹, C_c = −Λ_c J_c H_c⁻¹,
//   d_c = Λ_c (J_c H_c⁻¹ c_c − J̇_c q̇)   (Eq. 4.6, the thesis's signs).
// F is the force applied TO the robot at the point, world frame [N].
//
// Singular limbs: when J_c H_c⁻¹ J_cᵀ (SPD when J_c has full row rank) has eigenvalues below
// kSingularRatio × its largest, Λ_c is its Moore–Penrose pseudo-inverse: in the limb's singular
// directions the torques cannot act on F (the structure carries that force, not modelled by
// Eq. 4.6); the pseudo-inverse gives the minimum-norm F, so the polytope is flat (dimension < 3)
// along them. Near-singular but above the ratio, Λ_c is the plain (large) inverse.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "controller/polytopes/polytope.h"
#include "engine/model/robot_model.h"

namespace ukemi::polytopes {

/// Eigenvalue ratio below which J_c H_c⁻¹ J_cᵀ is treated as singular (pseudo-inverse).
inline constexpr double kSingularRatio = 1e-10;

/// The limb's reduced dynamics at the current state and its affine force map (Eq. 4.4–4.6).
struct LimbDynamics {
  std::vector<int> joints;    ///< Joint indices (0..num_joints−1), the order of τ_c.
  Eigen::MatrixXd H;          ///< H_c: n_c × n_c diagonal block of the mass matrix.
  Eigen::VectorXd c;          ///< c_c: the limb's rows of the bias [N·m].
  Eigen::Matrix3Xd J;         ///< J_c: 3 × n_c, the limb's columns of the point Jacobian.
  Eigen::Vector3d Jdot_qdot;  ///< J̇_c q̇ [m/s²], world.
  Eigen::Matrix3d Lambda;     ///< Λ_c = (J_c H_c⁻¹ J_cᵀ)⁻¹ (or its pseudo-inverse) [kg].
  Eigen::Matrix3Xd C;         ///< C_c = −Λ_c J_c H_c⁻¹ (3 × n_c) [1/m].
  Eigen::Vector3d d;          ///< d_c = Λ_c (J_c H_c⁻¹ c_c − J̇_c q̇) [N].
  int rank = 0;               ///< Rank kept in Λ_c (3 unless singular).
};

/// Eq. 4.4–4.6 for the point p_F of `frame` and the limb's `joints`. Throws
/// std::invalid_argument on an unknown frame, an empty or out-of-range joint list, and
/// std::runtime_error if the mass-matrix block is not positive definite (Cholesky fails).
LimbDynamics ComputeLimbDynamics(const RobotModel& model, const std::string& frame,
                                 const Eigen::Vector3d& p_F, const std::vector<int>& joints);

/// The contact-force polytopes of one limb.
struct ContactPolytope {
  LimbDynamics limb;
  Eigen::VectorXd tau_lo, tau_hi;  ///< Torque box (Eq. 4.7) [N·m].
  Polytope actuation;              ///< {C_c τ + d_c : τ in the box} (Eq. 4.6–4.8, Fig. 4.1a).
  HRep cone;                       ///< Linearized friction cone (FrictionCone).
  Polytope feasible;               ///< actuation ∩ cone (Fig. 4.1b): its vertices feed the FDQP.
  bool ok() const { return feasible.ok(); }
};

/// The polytopes of a limb from its dynamics and a torque box: box image → H-rep → ∩ the
/// friction cone of surface normal `normal` (toward the robot, world), coefficient `friction`,
/// `generators` pyramid edges. A failure (empty, unbounded torques) is a status, not a throw;
/// bad arguments (sizes, FrictionCone's) throw std::invalid_argument.
ContactPolytope ComputeContactPolytope(const LimbDynamics& limb, const Eigen::VectorXd& tau_lo,
                                       const Eigen::VectorXd& tau_hi, const Eigen::Vector3d& normal,
                                       double friction, int generators);

/// The same with the joints' effort limits ±τ̄ (RobotModel::joint_effort(), Eq. 4.7); an
/// infinite limit gives a kNonFinite (unbounded) actuation polytope.
ContactPolytope ComputeContactPolytope(const RobotModel& model, const std::string& frame,
                                       const Eigen::Vector3d& p_F, const std::vector<int>& joints,
                                       const Eigen::Vector3d& normal, double friction,
                                       int generators);

/// Indices of joints by name, in the given order. Throws std::invalid_argument on an unknown one.
std::vector<int> JointIndices(const RobotModel& model, const std::vector<std::string>& names);

}  // namespace ukemi::polytopes
