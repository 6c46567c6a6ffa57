#pragma once
// The one quadratic-program interface of the project. Every QP the controller solves (the
// pre-impact whole-body QP, the adaptive-gain QP, the force-distribution QP, the LMPC) is written
// as a QpProblem and solved by a QpSolver chosen by name; a failed solve is a status the caller
// handles (keep the previous command, count it), never an exception and never a NaN.
//
//   minimize    ½ xᵀ H x + gᵀ x
//   subject to  A_eq x = b_eq
//               c_lower ≤ C x ≤ c_upper      (an infinite side is absent)
//               x_lower ≤ x ≤ x_upper        (empty vectors: no bounds; ±inf allowed)
//
// H must be symmetric positive definite for the active-set backend (the controller's problems
// always carry a small regularization); backends report kInvalidProblem otherwise.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace ukemi::qp {

struct QpProblem {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A_eq;  ///< m_eq × n (0 rows: none).
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd C;  ///< m_in × n (0 rows: none).
  Eigen::VectorXd c_lower, c_upper;
  Eigen::VectorXd x_lower, x_upper;  ///< n or empty.

  int num_variables() const { return static_cast<int>(H.rows()); }
};

enum class QpStatus {
  kOptimal,         ///< Solved to the backend's tolerance.
  kInfeasible,      ///< The constraints admit no point.
  kMaxIterations,   ///< Gave up; x is the last iterate (not to be used as a command).
  kNumericalError,  ///< Breakdown (singular system, NaN in the data).
  kInvalidProblem,  ///< Inconsistent sizes, H not positive definite, lower > upper.
};

/// "optimal", "infeasible", "max_iterations", "numerical_error", "invalid_problem".
const char* ToString(QpStatus status);

struct QpResult {
  QpStatus status = QpStatus::kNumericalError;
  Eigen::VectorXd x;
  double objective = 0;      ///< ½ xᵀHx + gᵀx at x.
  int iterations = 0;        ///< goldfarb_idnani: active-set changes; alglib: IPM iterations.
  double solve_time_ms = 0;  ///< Wall time of Solve (steady_clock), validation included.
  bool ok() const { return status == QpStatus::kOptimal; }
};

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  /// Solves `problem`. A backend may keep state between calls (the active-set backend warm
  /// starts from the previous active set when the problem has the same shape).
  virtual QpResult Solve(const QpProblem& problem) = 0;
  /// Forget any warm-start state.
  virtual void Reset() {}
  virtual std::string name() const = 0;
};

/// Backend names accepted by `controller qp NAME` and `--qp NAME`, default first.
const std::vector<std::string>& QpBackends();

/// A new solver for a name in QpBackends(); nullptr for an unknown name.
std::unique_ptr<QpSolver> MakeQpSolver(const std::string& backend);

/// `problem` with its equality rows [first, first + count) moved into the cost as
/// weight·‖A_r x − b_r‖² (H += 2w A_rᵀA_r, g −= 2w A_rᵀb_r): a problem those rows made infeasible
/// solved again with them as wishes. Throws std::invalid_argument for rows outside A_eq.
QpProblem WithEqualitiesAsCost(const QpProblem& problem, int first, int count, double weight);

/// What SolveRelaxing may relax in a problem its backend finds infeasible.
struct Relaxation {
  int first = 0, count = 0;  ///< Equality rows [first, first + count) to move into the cost ...
  double weight = 0;         ///< ... with this weight (WithEqualitiesAsCost); 0: no relaxation.
  int free_rows = 0;  ///< Then, if still infeasible, inequality rows [0, free_rows) left out.
};

/// Solves `problem`; when the backend reports it infeasible and `relax.weight` > 0, solves it
/// again with relax's equalities as a cost, then without its first `free_rows` inequalities.
/// *relaxed: an optimum of a relaxed problem. The result's solve time is the sum of the solves.
QpResult SolveRelaxing(QpSolver& solver, const QpProblem& problem, const Relaxation& relax,
                       bool* relaxed);

/// Largest violation of the problem's constraints at x (equalities, inequalities, bounds), ≥ 0.
double ConstraintViolation(const QpProblem& problem, const Eigen::VectorXd& x);

}  // namespace ukemi::qp
