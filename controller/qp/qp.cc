#include "controller/qp/qp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "controller/qp/alglib_backend.h"
#include "controller/qp/goldfarb_idnani.h"
#include "controller/qp/validate.h"

namespace ukemi::qp {

const char* ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kMaxIterations:
      return "max_iterations";
    case QpStatus::kNumericalError:
      return "numerical_error";
    case QpStatus::kInvalidProblem:
      return "invalid_problem";
  }
  return "unknown";
}

const std::vector<std::string>& QpBackends() {
  static const std::vector<std::string> kBackends = {"goldfarb_idnani", "alglib"};
  return kBackends;
}

std::unique_ptr<QpSolver> MakeQpSolver(const std::string& backend) {
  if (backend == "goldfarb_idnani") return std::make_unique<GoldfarbIdnaniSolver>();
  if (backend == "alglib") return std::make_unique<AlglibQpSolver>();
  return nullptr;
}

QpProblem WithEqualitiesAsCost(const QpProblem& problem, int first, int count, double weight) {
  const int m = static_cast<int>(problem.A_eq.rows());
  if (first < 0 || count < 0 || first + count > m)
    throw std::invalid_argument("WithEqualitiesAsCost: rows [" + std::to_string(first) + ", " +
                                std::to_string(first + count) + ") outside the " +
                                std::to_string(m) + " equalities");
  QpProblem out = problem;
  const auto A = problem.A_eq.middleRows(first, count);
  const auto b = problem.b_eq.segment(first, count);
  out.H.noalias() += 2 * weight * A.transpose() * A;
  out.g.noalias() -= 2 * weight * A.transpose() * b;
  const int rest = m - first - count;
  out.A_eq.resize(m - count, problem.A_eq.cols());
  out.b_eq.resize(m - count);
  out.A_eq.topRows(first) = problem.A_eq.topRows(first);
  out.A_eq.bottomRows(rest) = problem.A_eq.bottomRows(rest);
  out.b_eq.head(first) = problem.b_eq.head(first);
  out.b_eq.tail(rest) = problem.b_eq.tail(rest);
  return out;
}

QpResult SolveRelaxing(QpSolver& solver, const QpProblem& problem, const Relaxation& relax,
                       bool* relaxed) {
  QpResult r = solver.Solve(problem);
  *relaxed = false;
  if (r.status != QpStatus::kInfeasible || !(relax.weight > 0)) return r;
  double ms = r.solve_time_ms;
  QpProblem p = WithEqualitiesAsCost(problem, relax.first, relax.count, relax.weight);
  r = solver.Solve(p);
  ms += r.solve_time_ms;
  if (r.status == QpStatus::kInfeasible && relax.free_rows > 0) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    p.c_lower.head(relax.free_rows).setConstant(-kInf);
    p.c_upper.head(relax.free_rows).setConstant(kInf);
    r = solver.Solve(p);
    ms += r.solve_time_ms;
  }
  r.solve_time_ms = ms;
  *relaxed = r.ok();
  return r;
}

double ConstraintViolation(const QpProblem& p, const Eigen::VectorXd& x) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int n = p.num_variables();
  if (x.size() != n || !x.allFinite()) return kInf;
  double v = 0;
  if (p.A_eq.rows() > 0) {
    if (p.A_eq.cols() != n || p.b_eq.size() != p.A_eq.rows()) return kInf;
    v = std::max(v, (p.A_eq * x - p.b_eq).cwiseAbs().maxCoeff());
  }
  if (p.C.rows() > 0) {
    if (p.C.cols() != n || p.c_lower.size() != p.C.rows() || p.c_upper.size() != p.C.rows()) {
      return kInf;
    }
    const Eigen::VectorXd cx = p.C * x;
    for (Eigen::Index i = 0; i < cx.size(); ++i) {
      v = std::max({v, p.c_lower[i] - cx[i], cx[i] - p.c_upper[i]});
    }
  }
  if (p.x_lower.size() == n) v = std::max(v, (p.x_lower - x).maxCoeff());
  if (p.x_upper.size() == n) v = std::max(v, (x - p.x_upper).maxCoeff());
  return std::isnan(v) ? kInf : v;
}

namespace internal {
namespace {

// One vectorized pass (Eigen's allFinite() makes two): x·0 is 0 for finite x, NaN otherwise.
template <typename Derived>
bool AllFinite(const Eigen::MatrixBase<Derived>& m) {
  return m.size() == 0 || (m.array() * 0.0).sum() == 0.0;
}

}  // namespace

std::optional<QpStatus> ValidateProblem(const QpProblem& p) {
  const Eigen::Index n = p.H.rows();
  const bool sizes_ok =
      n > 0 && p.H.cols() == n && p.g.size() == n && p.b_eq.size() == p.A_eq.rows() &&
      (p.A_eq.rows() == 0 || p.A_eq.cols() == n) && p.c_lower.size() == p.C.rows() &&
      p.c_upper.size() == p.C.rows() && (p.C.rows() == 0 || p.C.cols() == n) &&
      (p.x_lower.size() == 0 || p.x_lower.size() == n) &&
      (p.x_upper.size() == 0 || p.x_upper.size() == n);
  if (!sizes_ok) return QpStatus::kInvalidProblem;
  if (!AllFinite(p.H) || !AllFinite(p.g) || !AllFinite(p.A_eq) || !AllFinite(p.b_eq) ||
      !AllFinite(p.C) || p.c_lower.hasNaN() || p.c_upper.hasNaN() || p.x_lower.hasNaN() ||
      p.x_upper.hasNaN()) {
    return QpStatus::kNumericalError;
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto sides_ok = [](const Eigen::VectorXd& lo, const Eigen::VectorXd& up) {
    for (Eigen::Index i = 0; i < lo.size(); ++i) {
      if (lo[i] > up[i] || lo[i] == kInf || up[i] == -kInf) return false;
    }
    return true;
  };
  if (!sides_ok(p.c_lower, p.c_upper)) return QpStatus::kInvalidProblem;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = p.x_lower.size() ? p.x_lower[i] : -kInf;
    const double up = p.x_upper.size() ? p.x_upper[i] : kInf;
    if (lo > up || lo == kInf || up == -kInf) return QpStatus::kInvalidProblem;
  }
  // Symmetric to a relative 1e-9 (products like JᵀWJ are symmetric only to round-off).
  const double scale = std::max(1.0, p.H.cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j + 1; i < n; ++i) {
      if (std::abs(p.H(i, j) - p.H(j, i)) > 1e-9 * scale) return QpStatus::kInvalidProblem;
    }
  }
  return std::nullopt;
}

}  // namespace internal
}  // namespace ukemi::qp
