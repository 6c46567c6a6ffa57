#pragma once
// Goldfarb–Idnani dual active-set QP solver (D. Goldfarb, A. Idnani, "A numerically stable dual
// method for solving strictly convex quadratic programs", Math. Programming 27:1–33, 1983), in
// the J = L⁻ᵀQ / R formulation with Givens rotations (Goldfarb & Idnani §4; M.J.D. Powell, "On
// the quadratic programming algorithm of Goldfarb and Idnani", Math. Prog. Study 25, 1985).
//
// Why our own: no fast dense QP solver (qpOASES, OSQP, eiquadprog, ProxQP, HPIPM) is packaged for
// Debian 12, and the controller needs ~0.1 ms solves of dense problems with 77–101 variables,
// 18–22 equalities and ~62 inequalities at every 5 ms tick. Interior-point codes that are packaged
// (Ipopt, ALGLIB's dense IPM) are one to two orders of magnitude slower on this size and cannot
// warm start. A dual active-set method is the right tool: H is positive definite (the controller
// regularizes), the unconstrained minimum is the start, and the active set changes little from
// one tick to the next, so the previous active set is an excellent warm start.
//
// Written from the paper (Eigen only); no third-party source was copied.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "controller/qp/qp.h"

namespace ukemi::qp {

class GoldfarbIdnaniSolver final : public QpSolver {
 public:
  struct Options {
    /// Cap on active-set changes (additions + drops); 0: 10·(n + constraint rows) + 100.
    int max_iterations = 0;
    /// A constraint counts as violated when it is off by more than this × max(1, |side|).
    double feasibility_tolerance = 1e-10;
    /// A new constraint is linearly dependent on the active set when the part of Jᵀa outside
    /// the active span is smaller than this × |Jᵀa|.
    double dependence_tolerance = 1e-10;
    /// A violated constraint that depends on the active set and is violated by at most this ×
    /// max(1, |side|) is round-off on a degenerate problem: it is left out of that solve
    /// instead of releasing active constraints for it (or calling the problem infeasible).
    double degenerate_tolerance = 1e-7;
    /// Start from the previous solve's active set when the shape (n and row counts) is the same.
    bool warm_start = true;
    /// Add a constraint with one Householder reflection of J's free columns instead of a
    /// sequence of Givens rotations (same result up to signs, fewer flops).
    bool householder_add = true;
    /// When H, A_eq and the rows with lower == upper are bitwise those of the previous solve
    /// (only g and the sides changed, as in an LMPC), reuse the Cholesky factor and the
    /// factorization after the equalities instead of recomputing them.
    bool reuse_factorization = true;
  };

  GoldfarbIdnaniSolver() = default;
  explicit GoldfarbIdnaniSolver(const Options& options) : options_(options) {}

  QpResult Solve(const QpProblem& problem) override;
  void Reset() override;
  std::string name() const override { return "goldfarb_idnani"; }

  /// Whether the last Solve started from the previous active set (false: cold start, or a warm
  /// start that broke down and fell back to cold).
  bool last_solve_warm_started() const { return last_warm_started_; }
  /// Inequality rows and bounds active at the last optimum (the warm-start set).
  int last_active_inequalities() const { return static_cast<int>(warm_set_.size()); }

 private:
  // A constraint row in one index space: [0, m_eq) rows of A_eq, [m_eq, m_eq + m_in) rows of C,
  // then one row per variable for the bounds (only when the problem has bounds).
  struct Active {
    int row;
    int8_t side;  ///< kEquality, kLower (aᵀx ≥ lo) or kUpper (aᵀx ≤ up, i.e. −aᵀx ≥ −up).
  };
  static constexpr int8_t kInactive = 0, kLower = 1, kUpper = 2, kEquality = 3, kRedundant = 4;

  // The steps of the method; they work on the members below.
  QpResult SolveOrThrow(const QpProblem& p);
  bool FactorH(const QpProblem& p);  // llt_, dense_, tail_sqrt_; false: H not positive definite.
  void Start(const QpProblem& p);
  bool SetUpRows(const QpProblem& p);  // lo_, up_, norms, tolerances; false: infeasible.
  QpStatus AddEqualities(const QpProblem& p);
  void SaveEqualities(const QpProblem& p);
  bool CanRestoreEqualities(const QpProblem& p) const;
  QpStatus RestoreEqualities(const QpProblem& p);
  bool AddWarmSet(const QpProblem& p);
  QpStatus Iterate(const QpProblem& p);
  void ComputeD(const QpProblem& p, int row, int8_t side);       // d = Jᵀa (sign of the side).
  double Slack(const QpProblem& p, int row, int8_t side) const;  // aᵀx − b (< 0: violated).
  double Tolerance(int row) const;
  double DegenerateTolerance(int row) const;  ///< degenerate_tolerance × max(1, |side|).
  bool StepDirections(bool need_r);           // z, r from d; false when a is dependent (z = 0).
  void AddToActiveSet(int row, int8_t side, double multiplier);
  void DropFromActiveSet(int position);
  void UpdateMultipliers(double t);

  Options options_;
  // Per-solve data.
  int n_ = 0, m_eq_ = 0, m_in_ = 0, m_bounds_ = 0, iterations_ = 0, max_iterations_ = 0;
  int q_ = 0;  // Active constraints: positions [0, q_eq_) equalities, [q_eq_, q_) inequalities.
  int q_eq_ = 0;
  Eigen::LLT<Eigen::MatrixXd> llt_;  // Of H's leading dense block H11 (dense_ × dense_).
  int dense_ = 0;
  Eigen::VectorXd tail_sqrt_;  // √ of H's trailing diagonal block.
  Eigen::MatrixXd J_, R_, upper_;
  Eigen::VectorXd householder_, workspace_;  // v = [1; essential] of the last reflection, J2 v.
  Eigen::VectorXd x_, u_, d_, z_, r_, lo_, up_, row_norm_, inv_norm_, tolerance_, cx_;
  double d2_norm2_ = 0;  // |d.tail(n − q)|², = zᵀa.
  std::vector<Active> active_;
  std::vector<int8_t> state_;
  // Warm start: the inequality part of the last optimal active set, and the shape it belongs to.
  std::vector<Active> warm_set_;
  int warm_n_ = -1, warm_m_eq_ = -1, warm_m_in_ = -1, warm_m_bounds_ = -1;
  bool last_warm_started_ = false;
  // reuse_factorization: the state after the equality phase and what it depends on.
  bool equality_cache_valid_ = false;
  Eigen::MatrixXd cache_H_, cache_A_eq_, cache_J_, cache_R11_, cache_zero_width_C_;
  std::vector<Active> cache_rows_;  // Rows of the equality phase: kEquality or kRedundant.
  int cache_m_in_ = -1, cache_m_bounds_ = -1;
};

}  // namespace ukemi::qp
