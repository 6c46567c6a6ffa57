#pragma once
// A small condensed linear MPC (thesis Appendix B and §4.3, in the spirit of the Copra library
// used by the thesis: a preview system, target / trajectory / control costs, per-step control
// constraints, one QP), and the CoM model of Eq. 4.26–4.27 with the combination of the per-contact
// force plans into one CoM trajectory (Eq. 4.31).
//
//   x_{k+1} = A x_k + B u_k + e,   k = 0..N−1                                        (Eq. B.1)
//   X = Φ x_0 + Ψ U + ζ,   X = [x_1; ...; x_N],  U = [u_0; ...; u_{N−1}]            (Eq. B.9)
//   Φ = [A; A²; ...; A^N],  Ψ(k, j) = A^{k−j} B (j ≤ k, block rows k = 0..N−1 ↔ x_{k+1}),
//   ζ_k = Σ_{i=0}^{k} A^i e                                                          (Eq. B.12)
//
// X does NOT include x_0: B.10 lists x_0 first but B.12's Φ starts at A and ζ at e, so B.12's
// blocks are x_1..x_N; we follow B.12 (x_0 is known and carries no decision).
//
//   minimize  (x_N − x_t)ᵀ W_t (x_N − x_t) + Σ_{k=1..N} (x_k − r_k)ᵀ W_r (x_k − r_k)
//             + Σ_{k=0..N−1} (u_k − u_ref)ᵀ W_u (u_k − u_ref)                   (Eq. 4.29, 4.30)
//   s.t.      G u_k ≤ f,  u_lo ≤ u_k ≤ u_hi  (every step k; the force polytope, Eq. 4.8)
//             x_lo ≤ x_k ≤ x_hi              (every step k = 1..N, optional)
//
// W_t, W_r, W_u diagonal (vectors). The QP is in U only (condensed): H = 2(ΨᵀWΨ + W_U), i.e. the
// QP objective ½UᵀHU + gᵀU equals E^d of Eq. 4.29 minus its constant term (Eq. 4.30 with
// H = 2Q, g = 2l). No automatic regularization: H is positive definite iff W_u > 0 (the caller's
// control cost is the regularization; without it the active-set backend reports
// kInvalidProblem).
#include <Eigen/Core>
#include <vector>

#include "controller/qp/qp.h"

namespace ukemi::preview {

/// x_{k+1} = A x_k + B u_k + e (Eq. B.1), from x0, over N steps.
struct PreviewSystem {
  Eigen::MatrixXd A;  ///< n × n.
  Eigen::MatrixXd B;  ///< n × m.
  Eigen::VectorXd e;  ///< n (the bias; E_c of Eq. 4.27).
  Eigen::VectorXd x0;
  int N = 0;

  int state_dim() const { return static_cast<int>(A.rows()); }
  int control_dim() const { return static_cast<int>(B.cols()); }
  /// Sizes consistent, N ≥ 1, everything finite.
  bool valid() const;
};

/// Eq. B.9–B.12 with X = [x_1..x_N] (x_0 excluded, see above).
struct CondensedSystem {
  Eigen::MatrixXd Phi;   ///< nN × n.
  Eigen::MatrixXd Psi;   ///< nN × mN, block lower triangular.
  Eigen::VectorXd zeta;  ///< nN.
};
CondensedSystem Condense(const PreviewSystem& system);

struct LmpcResult {
  qp::QpStatus status = qp::QpStatus::kNumericalError;
  Eigen::MatrixXd U;  ///< N × m, row k = u_kᵀ. Zero unless status is kOptimal.
  Eigen::MatrixXd X;  ///< N × n, row k = x_{k+1}ᵀ (x_0 is the system's). Zero unless kOptimal.
  double objective = 0;  ///< The QP objective (E^d minus its constant).
  int iterations = 0;
  double solve_time_ms = 0;  ///< The QP solve only (QpResult::solve_time_ms).
  double build_time_ms = 0;  ///< Condensing and assembling the QP.
  bool ok() const { return status == qp::QpStatus::kOptimal; }
};

/// The condensed LMPC on one PreviewSystem. Costs and constraints are set, then Solve builds one
/// qp::QpProblem and solves it with the given solver (the solver may warm start across calls).
class Lmpc {
 public:
  explicit Lmpc(PreviewSystem system);

  const PreviewSystem& system() const { return system_; }
  /// A new initial state (re-solving from the current state); keeps the costs and constraints.
  void set_initial_state(const Eigen::VectorXd& x0);

  /// (x_N − target)ᵀ diag(weight) (x_N − target) (Eq. 4.29, first term).
  void SetTargetCost(const Eigen::VectorXd& target, const Eigen::VectorXd& weight);
  /// Σ_{k=1..N} (x_k − r_k)ᵀ diag(weight) (x_k − r_k); `reference` has n entries (the same r for
  /// every step) or nN entries (r_1..r_N stacked).
  void SetTrajectoryCost(const Eigen::VectorXd& reference, const Eigen::VectorXd& weight);
  /// Σ_k (u_k − u_ref)ᵀ diag(weight) (u_k − u_ref) (Eq. 4.29, second term, u_ref = 0 there);
  /// `reference` empty: 0.
  void SetControlCost(const Eigen::VectorXd& weight,
                      const Eigen::VectorXd& reference = Eigen::VectorXd());
  /// G u_k ≤ f at every step (G is r × m); several calls stack their rows.
  void AddControlConstraint(const Eigen::MatrixXd& G, const Eigen::VectorXd& f);
  /// u_lo ≤ u_k ≤ u_hi at every step (m entries each, ±inf allowed).
  void SetControlBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  /// x_lo ≤ x_k ≤ x_hi at every step k = 1..N (n entries each, ±inf allowed).
  void SetStateBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  void ClearCostsAndConstraints();

  /// The QP in U (mN variables). Sets *valid to false (and returns an empty problem) when the
  /// system, a cost or a constraint has inconsistent sizes or non-finite entries.
  qp::QpProblem BuildProblem(bool* valid = nullptr) const;
  /// Builds and solves, with the decision vector scaled by diag(H)^{-1/2} (Jacobi scaling: the
  /// same minimizer, a unit-diagonal Hessian for the solver). Invalid data → kInvalidProblem
  /// without calling the solver; any non-optimal status leaves U and X zero (never NaN), never
  /// throws.
  LmpcResult Solve(qp::QpSolver& solver) const;

 private:
  PreviewSystem system_;
  Eigen::VectorXd target_, target_weight_;
  Eigen::VectorXd trajectory_reference_, trajectory_weight_;
  Eigen::VectorXd control_weight_, control_reference_;
  std::vector<Eigen::MatrixXd> G_;
  std::vector<Eigen::VectorXd> f_;
  Eigen::VectorXd u_lower_, u_upper_, x_lower_, x_upper_;
};

// ---------------------------------------------------------------------------------------------
// The CoM model of §4.3.

/// Eq. 4.26–4.27: x = (s, ṡ) ∈ R⁶, u = F_c ∈ R³, sampling T:
///   A = [I, T I; 0, I],  B = M⁻¹ [T²/2 I; T I],  e = E_c = [g_c T²/2; g_c T].
/// This is the exact zero-order-hold discretization of ẍ = u/M + g_c (a double integrator whose
/// input and bias are constant over each T; the continuous matrix is nilpotent, so
/// exp(𝒜T) = I + 𝒜T and ∫₀ᵀ exp(𝒜τ)dτ = IT + 𝒜T²/2 exactly).
PreviewSystem CenterOfMassSystem(double mass, const Eigen::Vector3d& g_c, double T,
                                 const Eigen::Matrix<double, 6, 1>& x0, int N);

/// Default weights of the CoM LMPC (Eq. 4.29: ω_x(3..5) ≫ ω_x(0..2) > ω_U), for forces of
/// 100–1000 N, velocities ~1 m/s, positions ~0.1 m, N T ~ 0.2 s:
///   ω_x position 1e2 [1/m²], ω_x velocity 1e4 [s²/m²], ω_U 1e-6 [1/N²] on every u_k.
/// Stopping 40 kg at 1 m/s within 0.225 s costs ~Σ(180 N)² × 1e-6 ≈ 0.5, which leaves a residual
/// velocity of ~0.5/1e4 ≈ 5e-5 m/s; a 1 cm position error costs 1e-2, a 1 cm/s velocity error 1.
/// Measured (M = 40 kg, ṡ⁰ = (1.2, −0.4, −0.8) m/s, g_c = (0.5, 0, −4.9), N = 15, T = 15 ms, no
/// polytope): ‖ṡ_N‖ = 4e-5 m/s, ‖s_N − s⁰‖ = 9 cm, max |F| = 526 N. The position is purposely
/// soft (compliance): position 1e4, velocity 1e6 hold it to 2 mm but need 827 N peaks.
struct CenterOfMassWeights {
  double position = 1e2;
  double velocity = 1e4;
  double control = 1e-6;
};

/// An Lmpc on CenterOfMassSystem with the target cost of Eq. 4.29 (x_target = (s⁰, 0)) and the
/// control cost, and, when G has rows, the force polytope G F_c ≤ h at every step (Eq. 4.8).
Lmpc MakeCenterOfMassLmpc(double mass, const Eigen::Vector3d& g_c, double T,
                          const Eigen::Matrix<double, 6, 1>& x0, int N,
                          const Eigen::MatrixXd& G = Eigen::MatrixXd(),
                          const Eigen::VectorXd& h = Eigen::VectorXd(),
                          const CenterOfMassWeights& weights = {});

/// The CoM trajectory of Eq. 4.31 from the per-contact force plans: over step k (t ∈ [kT,(k+1)T))
///   s̈ = (1/M) Σ_c F_c,k + g,
/// integrated exactly (piecewise-constant acceleration) from the real CoM state (s⁰, ṡ⁰).
class CenterOfMassTrajectory {
 public:
  struct State {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    Eigen::Vector3d sd = Eigen::Vector3d::Zero();
    Eigen::Vector3d sdd = Eigen::Vector3d::Zero();
  };

  CenterOfMassTrajectory() = default;
  /// `forces`: one N × 3 plan per contact (LmpcResult::U), all with the same N. Returns an empty
  /// trajectory (empty() true, Sample(t) gives (s0, sd0, g)) when the plans are inconsistent,
  /// M ≤ 0 or T ≤ 0.
  static CenterOfMassTrajectory Combine(double mass, const Eigen::Vector3d& g, double T,
                                        const Eigen::Vector3d& s0, const Eigen::Vector3d& sd0,
                                        const std::vector<Eigen::MatrixXd>& forces);

  /// The trajectory at t ∈ [0, N T]: step k = ⌊t/T⌋ (right-continuous at the knots), τ = t − kT,
  ///   s = s_k + ṡ_k τ + ½ s̈_k τ²,  ṡ = ṡ_k + s̈_k τ,  s̈ = s̈_k.
  /// t is clamped to [0, N T]; at (and past) t = N T the sample is the end state with the last
  /// step's acceleration s̈_{N−1} (left limit).
  State Sample(double t) const;

  bool empty() const { return acceleration_.cols() == 0; }
  int steps() const { return static_cast<int>(acceleration_.cols()); }
  double period() const { return T_; }
  double duration() const { return T_ * steps(); }
  /// Knot values: columns k = 0..N (positions, velocities), k = 0..N−1 (accelerations).
  const Eigen::Matrix3Xd& positions() const { return position_; }
  const Eigen::Matrix3Xd& velocities() const { return velocity_; }
  const Eigen::Matrix3Xd& accelerations() const { return acceleration_; }

 private:
  double T_ = 0;
  Eigen::Vector3d g_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3Xd position_ = Eigen::Matrix3Xd::Zero(3, 1);
  Eigen::Matrix3Xd velocity_ = Eigen::Matrix3Xd::Zero(3, 1);
  Eigen::Matrix3Xd acceleration_;  ///< 3 × N.
};

}  // namespace ukemi::preview
