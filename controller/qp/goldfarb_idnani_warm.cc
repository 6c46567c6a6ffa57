// Goldfarb–Idnani: starting a solve from the previous one (see goldfarb_idnani.h). Two ways,
// both optional: `reuse_factorization` keeps the factorization after the equalities when H and
// the equality rows are bitwise those of the previous solve (an LMPC), and `warm_start` adds the
// previous optimum's active inequalities before the dual iterations.
#include <algorithm>
#include <cmath>

#include "controller/qp/goldfarb_idnani.h"

namespace ukemi::qp {

void GoldfarbIdnaniSolver::SaveEqualities(const QpProblem& p) {
  cache_H_ = p.H;
  cache_A_eq_ = p.A_eq;
  cache_m_in_ = m_in_;
  cache_m_bounds_ = m_bounds_;
  cache_J_ = J_;
  cache_R11_ = R_.topLeftCorner(q_eq_, q_eq_).triangularView<Eigen::Upper>();
  cache_rows_.clear();
  cache_zero_width_C_.resize(0, n_);
  for (int row = 0; row < m_eq_ + m_in_ + m_bounds_; ++row) {
    if (state_[row] == kEquality || (state_[row] == kRedundant && row_norm_[row] > 0)) {
      cache_rows_.push_back({row, state_[row]});
    }
  }
  for (const Active& a : cache_rows_) {
    if (a.row >= m_eq_ && a.row < m_eq_ + m_in_) {
      cache_zero_width_C_.conservativeResize(cache_zero_width_C_.rows() + 1, n_);
      cache_zero_width_C_.bottomRows(1) = p.C.row(a.row - m_eq_);
    }
  }
  equality_cache_valid_ = true;
}

bool GoldfarbIdnaniSolver::CanRestoreEqualities(const QpProblem& p) const {
  if (!options_.reuse_factorization || !equality_cache_valid_ || cache_J_.rows() != n_ ||
      cache_m_in_ != m_in_ || cache_m_bounds_ != m_bounds_) {
    return false;
  }
  // The same rows with lower == upper (and nonzero), in the same order.
  size_t k = 0;
  Eigen::Index c = 0;
  for (int row = 0; row < m_eq_ + m_in_ + m_bounds_; ++row) {
    if (lo_[row] != up_[row] || row_norm_[row] == 0) continue;
    if (k == cache_rows_.size() || cache_rows_[k].row != row) return false;
    if (row >= m_eq_ && row < m_eq_ + m_in_) {
      if (c >= cache_zero_width_C_.rows() || cache_zero_width_C_.row(c) != p.C.row(row - m_eq_)) {
        return false;
      }
      ++c;
    }
    ++k;
  }
  return k == cache_rows_.size() && p.H == cache_H_ && p.A_eq == cache_A_eq_;
}

QpStatus GoldfarbIdnaniSolver::RestoreEqualities(const QpProblem& p) {
  // Same H and equality rows as when the cache was saved: same L, J and R11; only x changes.
  // The minimum on the equalities N x = b (N = L Q1 R11, J = L⁻ᵀQ) is
  // x = −J2 J2ᵀ g + J1 R11⁻ᵀ b.
  J_ = cache_J_;
  q_ = 0;
  for (const Active& a : cache_rows_) {
    state_[a.row] = a.side;
    if (a.side == kEquality) active_[q_++] = a;
  }
  q_eq_ = q_;
  Eigen::VectorXd b(q_eq_);
  for (int k = 0; k < q_eq_; ++k) b[k] = lo_[active_[k].row];
  const Eigen::VectorXd y = cache_R11_.triangularView<Eigen::Upper>().transpose().solve(b);
  const int free = n_ - q_eq_;
  x_.noalias() = J_.leftCols(q_eq_) * y;
  x_.noalias() -= J_.rightCols(free) * (J_.rightCols(free).transpose() * p.g);
  for (const Active& a : cache_rows_) {
    if (a.side == kRedundant && std::abs(Slack(p, a.row, kLower)) > 10 * Tolerance(a.row)) {
      return QpStatus::kInfeasible;
    }
  }
  return x_.allFinite() ? QpStatus::kOptimal : QpStatus::kNumericalError;
}

bool GoldfarbIdnaniSolver::AddWarmSet(const QpProblem& p) {
  // The previous active inequalities, added in their order as if they were equalities: x ends
  // at the minimum on that set, with multipliers u. That is a valid start of the dual method
  // (Goldfarb & Idnani's "S-pair") only if u ≥ 0. A constraint whose multiplier came out
  // negative (it has turned slack since the last tick) is then released: it leaves the
  // factorization and, as in the dual step of the method, its multiplier μ < 0 is raised to 0
  // (x += −μ z, u −= −μ r), which keeps x the minimum on the remaining set. One release at a
  // time, the most negative first, until u ≥ 0. Constraints dependent on those already added
  // are left out. Returns false on a breakdown (the caller starts cold).
  const int first_inequality = q_;
  for (const Active& a : warm_set_) {
    if (state_[a.row] != kInactive) continue;
    if ((a.side == kLower && !std::isfinite(lo_[a.row])) ||
        (a.side == kUpper && !std::isfinite(up_[a.row]))) {
      continue;
    }
    if (iterations_ >= max_iterations_) return false;
    ComputeD(p, a.row, a.side);
    if (!StepDirections(/*need_r=*/true)) continue;
    const double t = -Slack(p, a.row, a.side) / d2_norm2_;
    if (!std::isfinite(t)) return false;
    x_ += t * z_;
    for (int k = q_eq_; k < q_; ++k) u_[k] -= t * r_[k];  // Not clipped (see above).
    AddToActiveSet(a.row, a.side, t);
  }
  if (q_ == first_inequality) return false;
  for (;;) {
    double scale = 1;
    for (int k = q_eq_; k < q_; ++k) scale = std::max(scale, std::abs(u_[k]));
    int worst = -1;
    for (int k = q_eq_; k < q_; ++k) {
      if (u_[k] < -1e-12 * scale && (worst < 0 || u_[k] < u_[worst])) worst = k;
    }
    if (worst < 0) break;
    if (iterations_ >= max_iterations_) return false;
    const Active released = active_[worst];
    const double mu = u_[worst];
    DropFromActiveSet(worst);
    ComputeD(p, released.row, released.side);
    const bool independent = StepDirections(/*need_r=*/true);
    const double t = -mu;
    if (independent) x_ += t * z_;
    for (int k = q_eq_; k < q_; ++k) u_[k] -= t * r_[k];
    if (!x_.allFinite()) return false;
  }
  for (int k = q_eq_; k < q_; ++k) u_[k] = std::max(u_[k], 0.0);
  return true;
}

}  // namespace ukemi::qp
