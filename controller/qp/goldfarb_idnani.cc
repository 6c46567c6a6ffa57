// Goldfarb–Idnani dual active-set method (Goldfarb & Idnani 1983, see the header). Starting from
// the previous solve (factorization reuse, warm start) is in goldfarb_idnani_warm.cc.
//
// Notation of the paper: H = L Lᵀ (Cholesky, once per solve), N = the normals of the active
// constraints (q of them), L⁻¹N = Q [R; 0] with Q orthogonal and R upper triangular, and
// J = L⁻ᵀQ = [J1 J2] (J1: q columns). For a new constraint with normal a:
//   d = Jᵀa,  z = J2 d2 (primal step direction),  r = R⁻¹ d1 (change of the active multipliers).
// Adding a constraint zeroes d(q+1..n) by an orthogonal transformation of the free columns J2
// (a sequence of Givens rotations as in the paper, or by default one Householder reflection:
// the same factorization up to signs, 4n(n−q) instead of 6n(n−q) flops, in Eigen's matrix-vector
// kernels), and the new column of R is d(0..q). Dropping one deletes a column of R and restores
// the triangle with Givens rotations on its rows, applied to the columns of J as well.
//
// Equalities come first and are never dropped. Their multipliers are not tracked (nothing needs
// them), so only the inequality block of R is stored and d is computed from column q_eq on.
//
// Two-sided rows: a row (or a bound) is one constraint that is active at its lower or at its
// upper side, never both; a row with lower == upper is an equality. The normal of an upper side
// is −a, so every active constraint reads nᵀx ≥ b with a multiplier ≥ 0 (equalities: any sign).
// Bounds are rows with normal e_j, for which d = Jᵀe_j is row j of J and aᵀx is x_j.
#include "controller/qp/goldfarb_idnani.h"

#include <Eigen/Householder>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "controller/qp/validate.h"

namespace ukemi::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A Givens rotation (c, s) with c·p + s·q = √(p² + q²) and c·q − s·p = 0.
struct Givens {
  double c, s, norm;
};

inline Givens MakeGivens(double p, double q) {
  const double norm = std::sqrt(p * p + q * q);
  if (norm == 0) return {1, 0, 0};
  return {p / norm, q / norm, norm};
}

// (a, b) ← (c·a + s·b, c·b − s·a), elementwise over `size` entries `stride` apart.
inline void Rotate(double* a, double* b, int size, const Givens& g) {
  for (int i = 0; i < size; ++i) {
    const double x = a[i], y = b[i];
    a[i] = g.c * x + g.s * y;
    b[i] = g.c * y - g.s * x;
  }
}

inline void RotateStrided(double* a, double* b, int size, Eigen::Index stride, const Givens& g) {
  for (int i = 0; i < size; ++i) {
    const double x = a[i * stride], y = b[i * stride];
    a[i * stride] = g.c * x + g.s * y;
    b[i * stride] = g.c * y - g.s * x;
  }
}

// x = U⁻¹ for an upper-triangular U, by 2×2 blocks (X12 = −X11 U12 X22): n³/3 flops in
// matrix products, against n³ for a triangular solve with the identity on the right.
void InvertUpperTriangular(const Eigen::Ref<const Eigen::MatrixXd>& u,
                           Eigen::Ref<Eigen::MatrixXd> x) {
  const Eigen::Index n = u.rows();
  if (n <= 24) {
    x.setIdentity();
    u.triangularView<Eigen::Upper>().solveInPlace(x);
    return;
  }
  const Eigen::Index k = n / 2;
  InvertUpperTriangular(u.topLeftCorner(k, k), x.topLeftCorner(k, k));
  InvertUpperTriangular(u.bottomRightCorner(n - k, n - k), x.bottomRightCorner(n - k, n - k));
  x.bottomLeftCorner(n - k, k).setZero();
  const Eigen::MatrixXd t =
      u.topRightCorner(k, n - k) * x.bottomRightCorner(n - k, n - k).triangularView<Eigen::Upper>();
  x.topRightCorner(k, n - k).noalias() =
      -(x.topLeftCorner(k, k).triangularView<Eigen::Upper>() * t);
}

}  // namespace

void GoldfarbIdnaniSolver::Reset() {
  equality_cache_valid_ = false;
  warm_set_.clear();
  warm_n_ = warm_m_eq_ = warm_m_in_ = warm_m_bounds_ = -1;
  last_warm_started_ = false;
}

double GoldfarbIdnaniSolver::Tolerance(int row) const { return tolerance_[row]; }

double GoldfarbIdnaniSolver::DegenerateTolerance(int row) const {
  return tolerance_[row] * (options_.degenerate_tolerance / options_.feasibility_tolerance);
}

double GoldfarbIdnaniSolver::Slack(const QpProblem& p, int row, int8_t side) const {
  double ax;
  if (row < m_eq_) {
    ax = p.A_eq.row(row).dot(x_);
  } else if (row < m_eq_ + m_in_) {
    ax = p.C.row(row - m_eq_).dot(x_);
  } else {
    ax = x_[row - m_eq_ - m_in_];
  }
  return side == kUpper ? up_[row] - ax : ax - lo_[row];
}

void GoldfarbIdnaniSolver::ComputeD(const QpProblem& p, int row, int8_t side) {
  // All of d, though only d(q_eq..n) enters the step (R is upper triangular, so the
  // inequalities' part of r = R⁻¹d1 is R22⁻¹ d(q_eq..q)): |d| = |L⁻¹a| is the scale of the
  // dependence test, and a row close to the span of the equalities must count as dependent.
  if (row < m_eq_) {
    d_.noalias() = J_.transpose() * p.A_eq.row(row).transpose();
  } else if (row < m_eq_ + m_in_) {
    d_.noalias() = J_.transpose() * p.C.row(row - m_eq_).transpose();
  } else {
    d_ = J_.row(row - m_eq_ - m_in_).transpose();
  }
  if (side == kUpper) d_ = -d_;
}

bool GoldfarbIdnaniSolver::StepDirections(bool need_r) {
  const int free = n_ - q_;
  d2_norm2_ = d_.tail(free).squaredNorm();
  const bool dependent =
      d2_norm2_ <= options_.dependence_tolerance * options_.dependence_tolerance * d_.squaredNorm();
  if (dependent) {
    z_.setZero();
  } else {
    z_.noalias() = J_.rightCols(free) * d_.tail(free);
  }
  const int active_inequalities = q_ - q_eq_;
  if (need_r && active_inequalities > 0) {
    r_.segment(q_eq_, active_inequalities) =
        R_.block(q_eq_, q_eq_, active_inequalities, active_inequalities)
            .triangularView<Eigen::Upper>()
            .solve(d_.segment(q_eq_, active_inequalities));
  }
  return !dependent;
}

void GoldfarbIdnaniSolver::AddToActiveSet(int row, int8_t side, double multiplier) {
  const int free = n_ - q_;
  if (options_.householder_add && free > 2) {
    // One Householder reflection P = I − τvvᵀ with P d(q..n) = β e₁, applied as J2 ← J2 P.
    // With v = [1; essential] = (d2 − β e₁)/(d2₀ − β), the product J2 v that the update
    // J2 ← J2 − τ (J2 v) vᵀ needs is (z − β J2 e₁)/(d2₀ − β), z = J2 d2 being the step
    // direction StepDirections has just computed (every caller adds right after it, with J
    // unchanged): one matrix-vector product of the three an addition costs is saved.
    double tau, beta;
    householder_.resize(free);
    auto essential = householder_.tail(free - 1);
    d_.tail(free).makeHouseholder(essential, tau, beta);
    if (tau != 0) {
      householder_[0] = 1;
      workspace_.noalias() = (tau / (d_[q_] - beta)) * (z_ - beta * J_.col(q_));  // τ J2 v.
      J_.rightCols(free).noalias() -= workspace_ * householder_.transpose();
    }
    d_[q_] = beta;
    d_.tail(free - 1).setZero();
  } else {
    // Zero d(q+1..n−1) from the bottom: each rotation combines two columns of J (J ← J G) so
    // that d = Jᵀa becomes Gᵀd.
    for (int i = n_ - 1; i > q_; --i) {
      if (d_[i] == 0) continue;
      const Givens g = MakeGivens(d_[i - 1], d_[i]);
      Rotate(J_.col(i - 1).data(), J_.col(i).data(), n_, g);
      d_[i - 1] = g.norm;
      d_[i] = 0;
    }
  }
  // The new column of R: all of it for an equality (kept for reuse_factorization), the
  // inequality rows only otherwise (see ComputeD).
  const int from = side == kEquality ? 0 : q_eq_;
  R_.col(q_).segment(from, q_ + 1 - from) = d_.segment(from, q_ + 1 - from);
  active_[q_] = {row, side};
  u_[q_] = multiplier;
  state_[row] = side;
  ++q_;
  ++iterations_;
}

void GoldfarbIdnaniSolver::DropFromActiveSet(int position) {
  state_[active_[position].row] = kInactive;
  for (int k = position; k + 1 < q_; ++k) {
    active_[k] = active_[k + 1];
    u_[k] = u_[k + 1];
    R_.col(k).segment(q_eq_, k + 2 - q_eq_) = R_.col(k + 1).segment(q_eq_, k + 2 - q_eq_);
  }
  --q_;
  // R is now upper Hessenberg from column `position`: rotate rows k, k+1 back to a triangle.
  const Eigen::Index stride = R_.outerStride();
  for (int k = position; k < q_; ++k) {
    const Givens g = MakeGivens(R_(k, k), R_(k + 1, k));
    R_(k, k) = g.norm;
    R_(k + 1, k) = 0;
    if (k + 1 < q_) RotateStrided(&R_(k, k + 1), &R_(k + 1, k + 1), q_ - k - 1, stride, g);
    Rotate(J_.col(k).data(), J_.col(k + 1).data(), n_, g);
  }
  ++iterations_;
}

void GoldfarbIdnaniSolver::UpdateMultipliers(double t) {
  // u ← u − t r over the active inequalities, clipped at 0 against round-off.
  for (int k = q_eq_; k < q_; ++k) u_[k] = std::max(u_[k] - t * r_[k], 0.0);
}

bool GoldfarbIdnaniSolver::FactorH(const QpProblem& p) {
  // H = [H11 0; 0 D] with D diagonal, D being the trailing rows with nothing left of the
  // diagonal (the lower triangle is what a Cholesky factorization reads). The adaptive QP has
  // that shape (its K and B columns only carry ‖K‖², ‖B‖²): the factor and its inverse are then
  // computed for H11 only, (k/n)³ of the work, and L = blockdiag(L11, √D).
  int k = n_;
  while (k > 0 && (p.H.row(k - 1).head(k - 1).array() == 0).all()) --k;
  dense_ = k;
  const auto tail = p.H.diagonal().tail(n_ - k);
  if (!(tail.size() == 0 || tail.minCoeff() > 0)) return false;
  tail_sqrt_ = tail.cwiseSqrt();
  double min_pivot = tail.size() > 0 ? tail_sqrt_.minCoeff() : kInf;
  if (k > 0) {
    llt_.compute(p.H.topLeftCorner(k, k));
    if (llt_.info() != Eigen::Success) return false;
    min_pivot = std::min(min_pivot, llt_.matrixLLT().diagonal().minCoeff());
  }
  // Reject a numerically singular H: Eigen's LLT succeeds on a PSD matrix with round-off
  // pivots, which would make J = L⁻ᵀ meaningless.
  return min_pivot > 0 && min_pivot * min_pivot >= 1e-14 * p.H.diagonal().cwiseAbs().maxCoeff();
}

void GoldfarbIdnaniSolver::Start(const QpProblem& p) {
  // J = L⁻ᵀ, the unconstrained minimum x = −H⁻¹g, empty active set.
  const int k = dense_, t = n_ - dense_;
  J_.setZero(n_, n_);
  x_.resize(n_);
  if (k > 0) {
    upper_ = llt_.matrixLLT().transpose();  // L11ᵀ in its upper triangle.
    InvertUpperTriangular(upper_, J_.topLeftCorner(k, k));
    x_.head(k) = -llt_.solve(p.g.head(k));
  }
  J_.diagonal().tail(t) = tail_sqrt_.cwiseInverse();
  x_.tail(t) = -p.g.tail(t).cwiseQuotient(p.H.diagonal().tail(t));
  q_ = 0;
  q_eq_ = 0;
}

QpStatus GoldfarbIdnaniSolver::AddEqualities(const QpProblem& p) {
  // A_eq rows, then rows and bounds with lower == upper. The step length −s/(zᵀa) has either sign
  // and the multiplier is free, so no constraint is ever dropped here.
  const int rows = m_eq_ + m_in_ + m_bounds_;
  for (int row = 0; row < rows; ++row) {
    if (lo_[row] != up_[row] || state_[row] != kInactive) continue;
    q_eq_ = q_;  // Equality multipliers are not tracked: no r, no column of R.
    ComputeD(p, row, kLower);
    const double s = Slack(p, row, kLower);
    if (!StepDirections(/*need_r=*/false)) {
      // Dependent on the equalities already active, which x satisfies: consistent or not.
      if (std::abs(s) <= 10 * Tolerance(row)) {
        state_[row] = kRedundant;
        continue;
      }
      return QpStatus::kInfeasible;
    }
    const double t = -s / d2_norm2_;
    if (!std::isfinite(t)) return QpStatus::kNumericalError;
    x_ += t * z_;
    AddToActiveSet(row, kEquality, t);
  }
  q_eq_ = q_;
  return QpStatus::kOptimal;
}

QpStatus GoldfarbIdnaniSolver::Iterate(const QpProblem& p) {
  for (;;) {
    // Step 1: the most violated constraint (violation / |a|), each row at the side it violates.
    if (m_in_ > 0) cx_.noalias() = p.C * x_;
    int best_row = -1;
    int8_t best_side = kInactive;
    double best_violation = 0;
    const int rows = m_eq_ + m_in_ + m_bounds_;
    for (int row = m_eq_; row < rows; ++row) {
      if (state_[row] != kInactive) continue;
      const double ax = row < m_eq_ + m_in_ ? cx_[row - m_eq_] : x_[row - m_eq_ - m_in_];
      const double tolerance = Tolerance(row);
      double violation = 0;
      int8_t side = kInactive;
      if (lo_[row] - ax > tolerance) {
        violation = lo_[row] - ax;
        side = kLower;
      } else if (ax - up_[row] > tolerance) {
        violation = ax - up_[row];
        side = kUpper;
      }
      if (side != kInactive && violation * inv_norm_[row] > best_violation) {
        best_violation = violation * inv_norm_[row];
        best_row = row;
        best_side = side;
      }
    }
    if (best_row < 0) return QpStatus::kOptimal;

    // Step 2: move towards the new constraint, dropping active ones whose multiplier reaches
    // zero, until it is satisfied (full step, then it joins the active set).
    double multiplier = 0;
    for (;;) {
      if (iterations_ >= max_iterations_) return QpStatus::kMaxIterations;
      ComputeD(p, best_row, best_side);
      const bool independent = StepDirections(/*need_r=*/true);
      if (!independent && multiplier == 0 &&
          best_violation * row_norm_[best_row] <= DegenerateTolerance(best_row)) {
        // A combination of the active constraints, violated by round-off only: on a degenerate
        // problem (the FDQP: many α ≥ 0 active at a vertex of its feasible set) the dual step
        // would release active constraints to add it, or find none and call the problem
        // infeasible. Nothing has moved yet (multiplier 0): it is left out of this solve.
        state_[best_row] = kRedundant;
        break;
      }
      // Dual step length t1: the first active inequality whose multiplier would go negative.
      double t1 = kInf;
      int drop = -1;
      for (int k = q_eq_; k < q_; ++k) {
        if (r_[k] <= 1e-14) continue;
        const double ratio = u_[k] / r_[k];
        if (ratio < t1) {
          t1 = ratio;
          drop = k;
        }
      }
      // Primal step length t2: until the new constraint holds.
      const double s = Slack(p, best_row, best_side);
      const double t2 = independent ? -s / d2_norm2_ : kInf;
      if (t1 == kInf && t2 == kInf) return QpStatus::kInfeasible;
      const double t = std::min(t1, t2);
      if (!std::isfinite(t)) return QpStatus::kNumericalError;
      if (independent) x_ += t * z_;
      UpdateMultipliers(t);
      multiplier += t;
      if (t2 <= t1) {
        // d is still Jᵀa (J has not changed since ComputeD).
        AddToActiveSet(best_row, best_side, multiplier);
        break;
      }
      u_[drop] = 0;
      DropFromActiveSet(drop);
    }
  }
}

QpResult GoldfarbIdnaniSolver::Solve(const QpProblem& p) {
  try {
    return SolveOrThrow(p);
  } catch (...) {
    // Only std::bad_alloc can get here (Eigen's allocations); a solve never throws.
    Reset();
    QpResult result;
    result.status = QpStatus::kNumericalError;
    return result;
  }
}

bool GoldfarbIdnaniSolver::SetUpRows(const QpProblem& p) {
  const int rows = m_eq_ + m_in_ + m_bounds_;
  lo_.resize(rows);
  up_.resize(rows);
  row_norm_.resize(rows);
  if (m_eq_ > 0) {
    lo_.head(m_eq_) = p.b_eq;
    up_.head(m_eq_) = p.b_eq;
    row_norm_.head(m_eq_) = p.A_eq.rowwise().norm();
  }
  if (m_in_ > 0) {
    lo_.segment(m_eq_, m_in_) = p.c_lower;
    up_.segment(m_eq_, m_in_) = p.c_upper;
    row_norm_.segment(m_eq_, m_in_) = p.C.rowwise().norm();
  }
  if (m_bounds_ > 0) {
    lo_.tail(n_) = p.x_lower.size() ? p.x_lower : Eigen::VectorXd::Constant(n_, -kInf);
    up_.tail(n_) = p.x_upper.size() ? p.x_upper : Eigen::VectorXd::Constant(n_, kInf);
    row_norm_.tail(n_).setOnes();
  }
  tolerance_.resize(rows);
  inv_norm_.resize(rows);
  for (int row = 0; row < rows; ++row) {
    const double b = std::isfinite(lo_[row]) ? lo_[row] : up_[row];
    tolerance_[row] = options_.feasibility_tolerance * std::max(1.0, std::abs(b));
    inv_norm_[row] = row_norm_[row] > 0 ? 1 / row_norm_[row] : 0;
  }
  for (int row = 0; row < rows; ++row) {
    // A zero row holds or not on its own; it can never join the active set.
    if (row_norm_[row] == 0) {
      if (lo_[row] > Tolerance(row) || up_[row] < -Tolerance(row)) {
        return false;
      }
    }
  }
  return true;
}

QpResult GoldfarbIdnaniSolver::SolveOrThrow(const QpProblem& p) {
  const auto start = std::chrono::steady_clock::now();
  QpResult result;
  const auto finish = [&](QpStatus status) {
    result.status = status;
    result.iterations = iterations_;
    if (status == QpStatus::kOptimal && !x_.allFinite()) result.status = QpStatus::kNumericalError;
    if (x_.size() == p.num_variables() && x_.allFinite()) {
      result.x = x_;
      result.objective = 0.5 * x_.dot(p.H * x_) + p.g.dot(x_);
    }
    if (result.status != QpStatus::kOptimal) Reset();
    result.solve_time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  iterations_ = 0;
  last_warm_started_ = false;
  x_.resize(0);
  if (const auto invalid = internal::ValidateProblem(p)) return finish(*invalid);

  n_ = p.num_variables();
  m_eq_ = static_cast<int>(p.A_eq.rows());
  m_in_ = static_cast<int>(p.C.rows());
  m_bounds_ = p.x_lower.size() > 0 || p.x_upper.size() > 0 ? n_ : 0;
  const int rows = m_eq_ + m_in_ + m_bounds_;

  // (The checks that need lo_, up_, row_norm_ come first: CanRestoreEqualities uses them.)
  if (!SetUpRows(p)) return finish(QpStatus::kInfeasible);
  bool restore = CanRestoreEqualities(p);
  if (!restore && !FactorH(p)) return finish(QpStatus::kInvalidProblem);

  max_iterations_ = options_.max_iterations > 0 ? options_.max_iterations : 10 * (n_ + rows) + 100;
  R_.resize(n_, n_);
  u_.resize(n_);
  d_.resize(n_);
  z_.resize(n_);
  r_.resize(n_);
  cx_.resize(m_in_);
  active_.resize(n_);
  state_.assign(rows, kInactive);
  for (int row = 0; row < rows; ++row) {
    if (row_norm_[row] == 0) state_[row] = kRedundant;
  }
  const std::vector<int8_t> initial_state = state_;

  const bool try_warm = options_.warm_start && !warm_set_.empty() && warm_n_ == n_ &&
                        warm_m_eq_ == m_eq_ && warm_m_in_ == m_in_ && warm_m_bounds_ == m_bounds_;
  QpStatus status = QpStatus::kOptimal;
  for (int attempt = try_warm ? 0 : 1; attempt < 2; ++attempt) {
    state_ = initial_state;
    if (restore) {
      status = RestoreEqualities(p);
    } else {
      Start(p);
      status = AddEqualities(p);
      if (status == QpStatus::kOptimal && options_.reuse_factorization) {
        SaveEqualities(p);
        restore = true;  // For a cold retry after a failed warm start.
      }
    }
    if (status != QpStatus::kOptimal) break;
    if (attempt == 0) {
      if (!AddWarmSet(p)) continue;
      last_warm_started_ = true;
    }
    status = Iterate(p);
    if (attempt == 0 && status != QpStatus::kOptimal) {
      // A warm start that ends anywhere but at the optimum (round-off accumulated along a
      // degenerate path) gets one cold retry before the failure is reported.
      last_warm_started_ = false;
      iterations_ = 0;
      continue;
    }
    break;
  }
  if (status == QpStatus::kOptimal) {
    warm_set_.clear();
    for (int k = 0; k < q_; ++k) {
      if (active_[k].side != kEquality) warm_set_.push_back(active_[k]);
    }
    warm_n_ = n_;
    warm_m_eq_ = m_eq_;
    warm_m_in_ = m_in_;
    warm_m_bounds_ = m_bounds_;
  }
  return finish(status);
}

}  // namespace ukemi::qp
