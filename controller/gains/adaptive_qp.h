#pragma once
// The post-impact adaptive-gain QP (thesis §3.3.2, Eq. 3.21–3.26): the sibling of the pre-impact
// whole-body QP (controller/wbc) whose decision vector also holds the PD gains of the joints that
// absorb the impact,
//
//   X = (q̈ [nv], λ [N_c N_g], K [N_s], B [N_s]),   K, B the diagonals of the selected joints'
//   gains,
//
// q̈ in RobotModel's velocity layout (base angular, base linear, joints), λ ≥ 0 the weights of the
// friction-cone generators of the contacts (as in wbc::WholeBodyQp, same order). With
// e = q_ref − q and ė = q̇_ref − q̇ known at the current state (q_ref: the configuration at the
// impact, q̇_ref = 0, §3.3), the servo law τ = K e + B ė (Eq. 3.9, 3.28) is linear in X.
//
//   minimize  Σ_k w_k E_k + w_λ‖λ‖² + w_K‖K‖² + w_B‖B‖² (+ ½ε‖q̈‖²)                   (Eq. 3.25)
//   s.t.  floating-base rows of the EoM:  H_b q̈ + c_b − (JᵀGλ)_b = 0                  (Eq. 3.9)
//         selected joints:  H_S q̈ + c_S − (JᵀGλ)_S = K∘e_S + B∘ė_S                  (Eq. 3.26)
//                           −τ̄_S ≤ K∘e_S + B∘ė_S ≤ τ̄_S                            (Eq. 3.26)
//         other joints:     −τ̄_NS ≤ H_NS q̈ + c_NS − (JᵀGλ)_NS ≤ τ̄_NS               (Eq. 3.26)
//         contacts: no sliding (tangential velocity of the body's point centroid → 0 within ΔT,
//                   equality), no sinking (normal velocity of each point ≥ 0 after ΔT) (Eq. 3.22)
//         q̈_lo ≤ q̈ ≤ q̈_hi,  λ ≥ 0,  0 ≤ K ≤ K̄,  0 ≤ B ≤ B̄                          (Eq. 3.24)
//
// Choices where the thesis is silent or ad hoc:
//   - Sign of B: Eq. 3.23 and 3.26 print K e − B ė, Eq. 3.9, 3.28 and the discussion of Fig. 3.13
//     use K e + B ė with ė = 0 − q̇ (a damper needs +B ė with B ≥ 0); we use K e + B ė.
//   - Joints outside the selection: Eq. 3.26 only bounds their torque (default). Their servos in
//     fact keep their own PD gains, so NonSelectedServos may fix each torque to its servo law
//     clamp(K e + B ė, ±τ̄) instead (equalities).
//   - Joint position and velocity limits are purposely not constraints after the impact (§3.3.2,
//     "Important note"): a QP that cannot absorb the impact would fail and leave the robot stiff.
//     As the thesis suggests, the caller keeps the joints inside their limits with a high-weight,
//     stiff PostureTask (target q_ref) among `tasks`; by default no limit rows are added here.
//     `joint_limit_horizon` > 0 adds them as q̈ bounds, to measure what the thesis's choice costs.
//   - The objective is Eq. 3.25 as printed: w_λ‖λ‖² without ½ (Hessian 2w_λ), unlike
//     wbc::WbcSettings::lambda_weight (½w_λ‖λ‖²); ω_G is split into w_K and w_B (equal by default);
//     gains are penalized absolutely (not relative to previous values), as Eq. 3.25 does.
//   - Weights, bounds K̄, B̄, q̈ bounds: no values in the thesis; defaults below are ours.
//   - Joint selection (§3.3.2): the motors on the chains from each impacting body to the root;
//     SelectImpactJoints finds them from the Jacobian's structure (no kinematic tree needed).
#include <Eigen/Core>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "controller/qp/qp.h"
#include "controller/tasks/tasks.h"
#include "controller/wbc/whole_body_qp.h"

namespace ukemi {
class RobotModel;
}

namespace ukemi::gains {

struct AdaptiveQpSettings {
  double dt = 0.005;               ///< Control period ΔT of Eq. 3.22 [s].
  double lambda_weight = 1e-3;     ///< w_λ (Eq. 3.25) [1/N²]; λ are generator weights [N].
  double stiffness_weight = 1e-5;  ///< w_K (the thesis's ω_G) [(rad/(N·m))²].
  double damping_weight = 1e-5;    ///< w_B (the thesis's ω_G) [(rad/(N·m·s))²].
  double regularization = 1e-6;    ///< ε on q̈ (keeps H positive definite).
  int generators = 4;              ///< N_g, friction-cone generators per contact point.
  bool torque_limits = true;  ///< The torque rows of Eq. 3.26 (joints of infinite effort: none).
  /// K̄ and B̄ of Eq. 3.24 for every joint [N·m/rad], [N·m·s/rad]; per joint (num_joints values,
  /// indexed by joint) when the vectors are non-empty.
  double max_stiffness = 5000, max_damping = 300;
  Eigen::VectorXd max_stiffness_per_joint, max_damping_per_joint;
  /// |q̈_joint| bound of Eq. 3.24 [rad/s²] (inf: none; the base is never bounded).
  double max_joint_acceleration = std::numeric_limits<double>::infinity();
  /// > 0: the selected joints' position limits as q̈ bounds over this horizon h [s],
  /// lo ≤ q + q̇h + ½q̈h² ≤ hi. 0 (default): none, the thesis's choice (§3.3.2).
  double joint_limit_horizon = 0;
  /// w_Δ of an added w_Δ(‖K − K_prev‖² + ‖B − B_prev‖²) when Build gets the previous gains (not
  /// in Eq. 3.25, which penalizes only their size and lets them jump between ticks) [same unit
  /// as w_K]; 0: none, the thesis's objective.
  double gain_rate_weight = 0;
  /// Per joint (num_joints; empty: none, the thesis's QP), the stiffness K_lim a selected joint
  /// keeps at least while it heads for a limit that braking at half its torque could not stop it
  /// short of by `limit_band`: K ≥ min(K_lim, 0.9 τ̄/|e|) when K e pushes it away from that limit
  /// (not the thesis's, which leaves limits to the posture task, §3.3.2; docs/controller.md,
  /// "Stiff near a limit").
  Eigen::VectorXd limit_stiffness;
  double limit_band = 0.1;  ///< [rad]
  /// > 0: a QP the no-sliding rows (Eq. 3.22) make infeasible is solved again with them as the
  /// cost w‖Jt q̈ + J̇t q̇ + v_t/ΔT‖² of this weight [s⁴/m²] (AdaptiveGainStep; not the thesis's,
  /// whose failed QP keeps the previous gains, §3.3.2); 0: not.
  double no_slip_relax_weight = 0;
  /// With the previous gains (Build's `previous`): K ≥ min(K_prev, 0.9 τ̄/|e|) for every selected
  /// joint, a stiffness that rises and settles as in Fig. 3.11d and 3.13a, not one that chatters
  /// between 0 and K̄ (not the thesis's; docs/controller.md "Gain chatter"); false: Eq. 3.24.
  bool monotone_stiffness = false;
};

/// The PD gains (num_joints each, by joint) of the servos of the joints outside the selection;
/// empty: only their torque bounds (Eq. 3.26, third row, the thesis).
struct NonSelectedServos {
  Eigen::VectorXd K, B;
};

/// The QP and its layout. Equalities: [0, nv − nj) base EoM, then one per selected joint (in
/// `selected` order), then 2 per contact (Eq. 3.22), then one per non-selected joint with a servo
/// law. Inequalities: the selected torque rows, the non-selected torque rows, then one per contact
/// point (Eq. 3.22).
struct AdaptiveProblem {
  qp::QpProblem qp;
  int nv = 0, num_lambda = 0, num_selected = 0;
  int num_equalities = 0, num_inequalities = 0;
  /// The contacts' no-sliding rows (Eq. 3.22, 2 per contact): equalities [no_slip_row,
  /// no_slip_row + 2 num_contacts).
  int num_contacts = 0, no_slip_row = 0;
  int num_torque_rows = 0;  ///< The first inequalities: the selected, then the others' torque rows.
  std::vector<int> selected;  ///< Joint indices of K and B, in X's order.
  Eigen::VectorXd e, ed;      ///< e_S = q_ref − q, ė_S = q̇_ref − q̇ of the selected joints.
  Eigen::VectorXd max_torque;                     ///< τ̄_S of the selected joints.
  std::vector<std::string> generator_frames;      ///< Body of each λ.
  std::vector<Eigen::Vector3d> generator_points;  ///< World point of each λ.
  std::vector<Eigen::Vector3d> generator_dirs;    ///< Unit force direction of each λ.

  int lambda_offset() const { return nv; }
  int stiffness_offset() const { return nv + num_lambda; }
  int damping_offset() const { return nv + num_lambda + num_selected; }
};

/// The gains in force (num_joints each, by joint) for `gain_rate_weight`; empty: no such term.
struct PreviousGains {
  Eigen::VectorXd K, B;
};

/// A solution, decoded.
struct AdaptiveGains {
  Eigen::VectorXd qdd;     ///< Joint accelerations q̈ (num_joints) [rad/s²].
  Eigen::VectorXd lambda;  ///< Generator weights λ ≥ 0 [N].
  Eigen::VectorXd K, B;    ///< Gains of the selected joints (AdaptiveProblem::selected order).
  Eigen::VectorXd tau;     ///< τ_S = K∘e_S + B∘ė_S of the selected joints [N·m] (Eq. 3.28).
};

class AdaptiveQp {
 public:
  explicit AdaptiveQp(AdaptiveQpSettings settings) : settings_(std::move(settings)) {}
  const AdaptiveQpSettings& settings() const { return settings_; }

  /// The QP at the model's current state. `selected`: joint indices (0 ≤ j < num_joints, no
  /// repeats; see SelectImpactJoints); q_ref, qd_ref: num_joints. Throws std::invalid_argument for
  /// inconsistent sizes or indices, naming the value.
  AdaptiveProblem Build(const RobotModel& model, const std::vector<const tasks::Task*>& tasks,
                        const std::vector<wbc::SupportContact>& contacts,
                        const std::vector<int>& selected, const Eigen::VectorXd& q_ref,
                        const Eigen::VectorXd& qd_ref, const NonSelectedServos& others = {},
                        const PreviousGains& previous = {}) const;

  /// q̈ (joints), λ, K, B and τ_S of a solution x of p.qp.
  static AdaptiveGains Decode(const RobotModel& model, const AdaptiveProblem& p,
                              const Eigen::VectorXd& x);

 private:
  AdaptiveQpSettings settings_;
};

/// The joints on the kinematic chains from each frame to the root (§3.3.2), sorted: those whose
/// columns of the translational Jacobian of the frame's origin or of three points around it are
/// non-zero (a revolute axis cannot pass through all four).
std::vector<int> SelectImpactJoints(const RobotModel& model,
                                    const std::vector<std::string>& frames);

}  // namespace ukemi::gains
