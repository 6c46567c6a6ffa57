// ALGLIB backend. Of ALGLIB's QP solvers the dense IPM (Vanderbei's formulation) is the one
// used: it takes two-sided general constraints and bounds natively (minqpsetlc2dense,
// minqpsetbc), its iteration count hardly depends on the active set, and it reports
// inconsistent constraints (-3, -2) instead of stalling. BLEIC is an active-set method that
// needs a feasible start and copes poorly with many degenerate constraints; DENSE-AUL is an
// augmented Lagrangian whose accuracy is set by a penalty (1e-6-ish), too loose for a reference.
#include "controller/qp/alglib_backend.h"

#include <optimization.h>  // ALGLIB (/usr/include/libalglib).

#include <Eigen/Cholesky>
#include <chrono>
#include <limits>
#include <vector>

#include "controller/qp/validate.h"

namespace ukemi::qp {

QpResult AlglibQpSolver::Solve(const QpProblem& p) {
  const auto start = std::chrono::steady_clock::now();
  QpResult result;
  const auto finish = [&](QpStatus status) {
    result.status = status;
    if (result.x.size() == p.num_variables() && result.x.allFinite()) {
      result.objective = 0.5 * result.x.dot(p.H * result.x) + p.g.dot(result.x);
    } else {
      result.x.resize(0);
      if (result.status == QpStatus::kOptimal) result.status = QpStatus::kNumericalError;
    }
    result.solve_time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  if (const auto invalid = internal::ValidateProblem(p)) return finish(*invalid);
  // The IPM does not check convexity; reject a non-PD H as the active-set backend does.
  Eigen::LLT<Eigen::MatrixXd> llt(p.H);
  if (llt.info() != Eigen::Success) return finish(QpStatus::kInvalidProblem);
  {
    const auto diag = llt.matrixLLT().diagonal();
    if (!(diag.minCoeff() > 0) ||
        diag.minCoeff() * diag.minCoeff() < 1e-14 * p.H.diagonal().cwiseAbs().maxCoeff()) {
      return finish(QpStatus::kInvalidProblem);
    }
  }

  const int n = p.num_variables();
  const int m_eq = static_cast<int>(p.A_eq.rows());
  const int m_in = static_cast<int>(p.C.rows());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  try {
    alglib::minqpstate state;
    alglib::minqpcreate(n, state);
    // Row-major copies for ALGLIB.
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const RowMajor h = p.H;
    alglib::real_2d_array a_h;
    a_h.setcontent(n, n, h.data());
    alglib::minqpsetquadraticterm(state, a_h, /*isupper=*/true);
    alglib::real_1d_array a_g;
    a_g.setcontent(n, p.g.data());
    alglib::minqpsetlinearterm(state, a_g);
    if (p.x_lower.size() || p.x_upper.size()) {
      const Eigen::VectorXd lo = p.x_lower.size() ? p.x_lower : Eigen::VectorXd::Constant(n, -kInf);
      const Eigen::VectorXd up = p.x_upper.size() ? p.x_upper : Eigen::VectorXd::Constant(n, kInf);
      alglib::real_1d_array a_lo, a_up;
      a_lo.setcontent(n, lo.data());
      a_up.setcontent(n, up.data());
      alglib::minqpsetbc(state, a_lo, a_up);
    }
    if (m_eq + m_in > 0) {
      RowMajor a(m_eq + m_in, n);
      Eigen::VectorXd lo(m_eq + m_in), up(m_eq + m_in);
      if (m_eq) {
        a.topRows(m_eq) = p.A_eq;
        lo.head(m_eq) = p.b_eq;
        up.head(m_eq) = p.b_eq;
      }
      if (m_in) {
        a.bottomRows(m_in) = p.C;
        lo.tail(m_in) = p.c_lower;
        up.tail(m_in) = p.c_upper;
      }
      alglib::real_2d_array a_a;
      a_a.setcontent(m_eq + m_in, n, a.data());
      alglib::real_1d_array a_lo, a_up;
      a_lo.setcontent(m_eq + m_in, lo.data());
      a_up.setcontent(m_eq + m_in, up.data());
      alglib::minqpsetlc2dense(state, a_a, a_lo, a_up);
    }
    // Scales: ALGLIB's stopping test is scale dependent. Unit scales (its default): scaling by
    // H's diagonal (minqpsetscaleautodiag) made the IPM stop early (termination 7, constraint
    // violation 1.9e-5) on the adaptive-gain QPs, whose diagonal (1e-6 regularization on q̈,
    // 2e-5 on K, B) says nothing of the variables' ranges (tests/controller/qp/data).
    alglib::minqpsetalgodenseipm(state, tolerance_);
    alglib::minqpoptimize(state);
    alglib::real_1d_array a_x;
    alglib::minqpreport report;
    alglib::minqpresults(state, a_x, report);
    result.iterations = static_cast<int>(report.inneriterationscount);
    result.x = Eigen::Map<const Eigen::VectorXd>(a_x.getcontent(), a_x.length());
    // Termination codes (optimization.h, minqpresults): > 0 success (7: stopping criteria too
    // stringent, best point returned: accepted when it satisfies the constraints), -2/-3
    // inconsistent constraints, -4 unbounded (impossible with PD H), -9 bad scales, -5 wrong
    // solver for the problem.
    const auto code = report.terminationtype;
    if (code == 7) {
      return finish(ConstraintViolation(p, result.x) <= 1e-6 ? QpStatus::kOptimal
                                                             : QpStatus::kNumericalError);
    }
    if (code > 0) return finish(QpStatus::kOptimal);
    if (code == -2 || code == -3) return finish(QpStatus::kInfeasible);
    if (code == -9 || code == -5) return finish(QpStatus::kInvalidProblem);
    return finish(QpStatus::kNumericalError);
  } catch (const alglib::ap_error&) {
    result.x.resize(0);
    return finish(QpStatus::kNumericalError);
  } catch (...) {
    // Solve never throws (bad_alloc included): a failed solve is a status.
    result.x.resize(0);
    return finish(QpStatus::kNumericalError);
  }
}

}  // namespace ukemi::qp
