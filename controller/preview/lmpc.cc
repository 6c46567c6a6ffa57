#include "controller/preview/lmpc.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

namespace ukemi::preview {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool Finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

// ±inf are allowed in bounds, NaN is not.
bool NoNan(const Eigen::VectorXd& v) { return !v.hasNaN(); }

double Ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

bool PreviewSystem::valid() const {
  const Eigen::Index n = A.rows();
  return N >= 1 && n > 0 && A.cols() == n && B.rows() == n && B.cols() > 0 && e.size() == n &&
         x0.size() == n && Finite(A) && Finite(B) && Finite(e) && Finite(x0);
}

CondensedSystem Condense(const PreviewSystem& s) {
  const int n = s.state_dim(), m = s.control_dim(), N = s.N;
  CondensedSystem c;
  c.Phi.resize(n * N, n);
  c.Psi = Eigen::MatrixXd::Zero(n * N, m * N);
  c.zeta.resize(n * N);
  // Eq. B.12: Φ_k = A^{k+1}, ζ_k = A ζ_{k−1} + e, first block column of Ψ: A^k B.
  Eigen::MatrixXd power = s.A;
  Eigen::MatrixXd AkB = s.B;
  Eigen::VectorXd zeta = s.e;
  for (int k = 0; k < N; ++k) {
    c.Phi.middleRows(n * k, n) = power;
    c.zeta.segment(n * k, n) = zeta;
    c.Psi.block(n * k, 0, n, m) = AkB;
    if (k + 1 < N) {
      power = s.A * power;
      AkB = s.A * AkB;
      zeta = s.A * zeta + s.e;
    }
  }
  // Ψ(k, j) = A^{k−j} B = Ψ(k − j, 0).
  for (int j = 1; j < N; ++j) {
    c.Psi.block(n * j, m * j, n * (N - j), m) = c.Psi.block(0, 0, n * (N - j), m);
  }
  return c;
}

Lmpc::Lmpc(PreviewSystem system) : system_(std::move(system)) {}

void Lmpc::set_initial_state(const Eigen::VectorXd& x0) { system_.x0 = x0; }

void Lmpc::SetTargetCost(const Eigen::VectorXd& target, const Eigen::VectorXd& weight) {
  target_ = target;
  target_weight_ = weight;
}

void Lmpc::SetTrajectoryCost(const Eigen::VectorXd& reference, const Eigen::VectorXd& weight) {
  trajectory_reference_ = reference;
  trajectory_weight_ = weight;
}

void Lmpc::SetControlCost(const Eigen::VectorXd& weight, const Eigen::VectorXd& reference) {
  control_weight_ = weight;
  control_reference_ = reference;
}

void Lmpc::AddControlConstraint(const Eigen::MatrixXd& G, const Eigen::VectorXd& f) {
  G_.push_back(G);
  f_.push_back(f);
}

void Lmpc::SetControlBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  u_lower_ = lower;
  u_upper_ = upper;
}

void Lmpc::SetStateBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  x_lower_ = lower;
  x_upper_ = upper;
}

void Lmpc::ClearCostsAndConstraints() {
  target_.resize(0);
  target_weight_.resize(0);
  trajectory_reference_.resize(0);
  trajectory_weight_.resize(0);
  control_weight_.resize(0);
  control_reference_.resize(0);
  G_.clear();
  f_.clear();
  u_lower_.resize(0);
  u_upper_.resize(0);
  x_lower_.resize(0);
  x_upper_.resize(0);
}

qp::QpProblem Lmpc::BuildProblem(bool* valid) const {
  auto fail = [valid]() {
    if (valid) *valid = false;
    return qp::QpProblem{};
  };
  if (!system_.valid()) return fail();
  const int n = system_.state_dim(), m = system_.control_dim(), N = system_.N;
  const int nv = m * N;
  // Sizes and finiteness of the costs and constraints.
  const bool has_target = target_.size() > 0 || target_weight_.size() > 0;
  if (has_target && (target_.size() != n || target_weight_.size() != n || !Finite(target_) ||
                     !Finite(target_weight_) || (target_weight_.array() < 0).any())) {
    return fail();
  }
  const bool has_trajectory = trajectory_reference_.size() > 0 || trajectory_weight_.size() > 0;
  if (has_trajectory &&
      ((trajectory_reference_.size() != n && trajectory_reference_.size() != n * N) ||
       trajectory_weight_.size() != n || !Finite(trajectory_reference_) ||
       !Finite(trajectory_weight_) || (trajectory_weight_.array() < 0).any())) {
    return fail();
  }
  if (control_weight_.size() > 0 && (control_weight_.size() != m || !Finite(control_weight_) ||
                                     (control_weight_.array() < 0).any())) {
    return fail();
  }
  if (control_reference_.size() > 0 &&
      (control_reference_.size() != m || !Finite(control_reference_))) {
    return fail();
  }
  int rows_per_step = 0;
  for (size_t i = 0; i < G_.size(); ++i) {
    if ((G_[i].rows() > 0 && G_[i].cols() != m) || f_[i].size() != G_[i].rows() || !Finite(G_[i]) ||
        !NoNan(f_[i])) {
      return fail();
    }
    rows_per_step += static_cast<int>(G_[i].rows());
  }
  const bool has_u_bounds = u_lower_.size() > 0 || u_upper_.size() > 0;
  if (has_u_bounds &&
      (u_lower_.size() != m || u_upper_.size() != m || !NoNan(u_lower_) || !NoNan(u_upper_))) {
    return fail();
  }
  const bool has_x_bounds = x_lower_.size() > 0 || x_upper_.size() > 0;
  if (has_x_bounds &&
      (x_lower_.size() != n || x_upper_.size() != n || !NoNan(x_lower_) || !NoNan(x_upper_))) {
    return fail();
  }

  const CondensedSystem c = Condense(system_);
  // Free response X_free = Φ x_0 + ζ (Eq. B.9 with U = 0).
  const Eigen::VectorXd free = c.Phi * system_.x0 + c.zeta;

  qp::QpProblem p;
  p.H = Eigen::MatrixXd::Zero(nv, nv);
  p.g = Eigen::VectorXd::Zero(nv);
  // Eq. 4.29–4.30: E = UᵀQU + 2lᵀU + const; the QP takes H = 2Q, g = 2l.
  if (control_weight_.size() > 0) {
    for (int k = 0; k < N; ++k) {
      p.H.diagonal().segment(m * k, m) += 2 * control_weight_;
      if (control_reference_.size() > 0) {
        p.g.segment(m * k, m) -= 2 * control_weight_.cwiseProduct(control_reference_);
      }
    }
  }
  if (has_target) {
    const auto Psi_N = c.Psi.bottomRows(n);
    const Eigen::VectorXd residual = free.tail(n) - target_;
    const Eigen::MatrixXd WPsi = target_weight_.asDiagonal() * Psi_N;
    p.H.noalias() += 2 * Psi_N.transpose() * WPsi;
    p.g.noalias() += 2 * WPsi.transpose() * residual;
  }
  if (has_trajectory) {
    Eigen::VectorXd residual = free;
    Eigen::VectorXd w(n * N);
    for (int k = 0; k < N; ++k) {
      residual.segment(n * k, n) -= trajectory_reference_.size() == n
                                        ? trajectory_reference_
                                        : trajectory_reference_.segment(n * k, n).eval();
      w.segment(n * k, n) = trajectory_weight_;
    }
    const Eigen::MatrixXd WPsi = w.asDiagonal() * c.Psi;
    p.H.noalias() += 2 * c.Psi.transpose() * WPsi;
    p.g.noalias() += 2 * WPsi.transpose() * residual;
  }
  p.H = 0.5 * (p.H + p.H.transpose()).eval();

  // Constraint rows: G u_k ≤ f per step, then the state-bound rows with a finite side.
  std::vector<int> state_rows;
  if (has_x_bounds) {
    for (int k = 0; k < N; ++k) {
      for (int i = 0; i < n; ++i) {
        if (std::isfinite(x_lower_[i]) || std::isfinite(x_upper_[i]))
          state_rows.push_back(n * k + i);
      }
    }
  }
  const int rows = rows_per_step * N + static_cast<int>(state_rows.size());
  p.C = Eigen::MatrixXd::Zero(rows, nv);
  p.c_lower = Eigen::VectorXd::Constant(rows, -kInf);
  p.c_upper = Eigen::VectorXd::Constant(rows, kInf);
  int r = 0;
  for (int k = 0; k < N; ++k) {
    for (size_t i = 0; i < G_.size(); ++i) {
      const int gr = static_cast<int>(G_[i].rows());
      if (gr == 0) continue;
      p.C.block(r, m * k, gr, m) = G_[i];
      p.c_upper.segment(r, gr) = f_[i];
      r += gr;
    }
  }
  for (int row : state_rows) {
    const int i = row % n;
    p.C.row(r) = c.Psi.row(row);
    p.c_lower[r] = x_lower_[i] - free[row];
    p.c_upper[r] = x_upper_[i] - free[row];
    ++r;
  }
  if (has_u_bounds) {
    p.x_lower = u_lower_.replicate(N, 1);
    p.x_upper = u_upper_.replicate(N, 1);
  }
  if (valid) *valid = true;
  return p;
}

LmpcResult Lmpc::Solve(qp::QpSolver& solver) const {
  LmpcResult out;
  const auto start = std::chrono::steady_clock::now();
  bool valid = false;
  qp::QpProblem p = BuildProblem(&valid);
  out.build_time_ms = Ms(start, std::chrono::steady_clock::now());
  const int n = std::max(system_.state_dim(), 0), m = std::max(system_.control_dim(), 0);
  const int N = std::max(system_.N, 0);
  out.U = Eigen::MatrixXd::Zero(N, m);
  out.X = Eigen::MatrixXd::Zero(N, n);
  if (!valid) {
    out.status = qp::QpStatus::kInvalidProblem;
    return out;
  }
  // Jacobi scaling U = D U', D = diag(H)^{-1/2}: H' = DHD has a unit diagonal. The minimizer is
  // the same; the interior-point backend's stopping test is scale dependent: on the N = 15 CoM
  // problem with a force polytope it stops ~2e-2 N from the optimum unscaled, ~4e-3 N scaled.
  const Eigen::VectorXd d =
      p.H.diagonal().unaryExpr([](double h) { return h > 0 ? 1 / std::sqrt(h) : 1.0; });
  p.H = d.asDiagonal() * p.H * d.asDiagonal();
  p.g = d.cwiseProduct(p.g);
  if (p.C.rows() > 0) p.C = p.C * d.asDiagonal();
  if (p.x_lower.size() > 0) {
    p.x_lower = p.x_lower.cwiseQuotient(d);
    p.x_upper = p.x_upper.cwiseQuotient(d);
  }
  const qp::QpResult r = solver.Solve(p);
  out.status = r.status;
  out.iterations = r.iterations;
  out.solve_time_ms = r.solve_time_ms;
  if (r.ok() && r.x.size() == m * N && r.x.allFinite()) {
    out.objective = r.objective;
    const Eigen::VectorXd u = d.cwiseProduct(r.x);
    out.U = Eigen::Map<const Eigen::MatrixXd>(u.data(), m, N).transpose();
    // X by stepping Eq. B.1 (equal to Φ x_0 + Ψ U + ζ, cheaper than condensing again).
    Eigen::VectorXd x = system_.x0;
    for (int k = 0; k < N; ++k) {
      x = system_.A * x + system_.B * u.segment(m * k, m) + system_.e;
      out.X.row(k) = x.transpose();
    }
  } else if (r.ok()) {
    out.status = qp::QpStatus::kNumericalError;
  }
  return out;
}

PreviewSystem CenterOfMassSystem(double mass, const Eigen::Vector3d& g_c, double T,
                                 const Eigen::Matrix<double, 6, 1>& x0, int N) {
  // Eq. 4.27.
  PreviewSystem s;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  s.A = Eigen::MatrixXd::Identity(6, 6);
  s.A.topRightCorner(3, 3) = T * I;
  s.B.resize(6, 3);
  s.B << (T * T / 2) * I, T * I;
  s.B /= mass;
  s.e.resize(6);
  s.e << g_c * (T * T / 2), g_c * T;
  s.x0 = x0;
  s.N = N;
  return s;
}

Lmpc MakeCenterOfMassLmpc(double mass, const Eigen::Vector3d& g_c, double T,
                          const Eigen::Matrix<double, 6, 1>& x0, int N, const Eigen::MatrixXd& G,
                          const Eigen::VectorXd& h, const CenterOfMassWeights& weights) {
  Lmpc lmpc(CenterOfMassSystem(mass, g_c, T, x0, N));
  // Eq. 4.29: x_target = (s⁰, 0).
  Eigen::VectorXd target = Eigen::VectorXd::Zero(6);
  target.head(3) = x0.head(3);
  Eigen::VectorXd w(6);
  w << Eigen::Vector3d::Constant(weights.position), Eigen::Vector3d::Constant(weights.velocity);
  lmpc.SetTargetCost(target, w);
  lmpc.SetControlCost(Eigen::VectorXd::Constant(3, weights.control));
  if (G.rows() > 0 || h.size() > 0) lmpc.AddControlConstraint(G, h);  // Eq. 4.8.
  return lmpc;
}

CenterOfMassTrajectory CenterOfMassTrajectory::Combine(double mass, const Eigen::Vector3d& g,
                                                       double T, const Eigen::Vector3d& s0,
                                                       const Eigen::Vector3d& sd0,
                                                       const std::vector<Eigen::MatrixXd>& forces) {
  CenterOfMassTrajectory t;
  t.T_ = T;
  t.g_ = g;
  t.position_.col(0) = s0;
  t.velocity_.col(0) = sd0;
  const bool ok_scalars = mass > 0 && T > 0 && std::isfinite(mass) && std::isfinite(T) &&
                          g.allFinite() && s0.allFinite() && sd0.allFinite();
  if (!ok_scalars || forces.empty()) return t;
  const Eigen::Index N = forces.front().rows();
  if (N < 1) return t;
  for (const Eigen::MatrixXd& F : forces) {
    if (F.rows() != N || F.cols() != 3 || !F.allFinite()) return t;
  }
  // Eq. 4.31, per step.
  t.acceleration_ = Eigen::Matrix3Xd::Zero(3, N);
  for (const Eigen::MatrixXd& F : forces) t.acceleration_ += F.transpose();
  t.acceleration_ /= mass;
  t.acceleration_.colwise() += g;
  t.position_.resize(3, N + 1);
  t.velocity_.resize(3, N + 1);
  t.position_.col(0) = s0;
  t.velocity_.col(0) = sd0;
  for (Eigen::Index k = 0; k < N; ++k) {
    const Eigen::Vector3d a = t.acceleration_.col(k);
    t.position_.col(k + 1) = t.position_.col(k) + T * t.velocity_.col(k) + (T * T / 2) * a;
    t.velocity_.col(k + 1) = t.velocity_.col(k) + T * a;
  }
  return t;
}

CenterOfMassTrajectory::State CenterOfMassTrajectory::Sample(double t) const {
  State out;
  if (empty()) {
    out.s = position_.col(0);
    out.sd = velocity_.col(0);
    out.sdd = g_;
    return out;
  }
  const int N = steps();
  if (!(t > 0)) t = 0;  // NaN → 0 as well.
  if (t >= duration()) {
    out.s = position_.col(N);
    out.sd = velocity_.col(N);
    out.sdd = acceleration_.col(N - 1);
    return out;
  }
  const int k = std::min(static_cast<int>(std::floor(t / T_)), N - 1);
  const double tau = t - k * T_;
  const Eigen::Vector3d a = acceleration_.col(k);
  out.s = position_.col(k) + tau * velocity_.col(k) + (tau * tau / 2) * a;
  out.sd = velocity_.col(k) + tau * a;
  out.sdd = a;
  return out;
}

}  // namespace ukemi::preview
