#include "controller/preview/force_distribution.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ukemi::preview {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

int Find(const FdqpInput& input, const std::string& name) {
  for (size_t c = 0; c < input.contacts.size(); ++c) {
    if (input.contacts[c].name == name) return static_cast<int>(c);
  }
  return -1;
}

bool InputValid(const FdqpInput& in, const FdqpSettings& s) {
  if (in.contacts.empty() || !(in.mass > 0) || !std::isfinite(in.mass) || !in.gravity.allFinite() ||
      !in.velocity.allFinite()) {
    return false;
  }
  for (const ContactPolytope& c : in.contacts) {
    if (c.vertices.cols() == 0 || !c.vertices.allFinite()) return false;
  }
  const double w[] = {s.k_weight, s.gravity_balance_weight, s.momentum_balance_weight,
                      s.regularization, s.k_regularization};
  for (double x : w) {
    if (!(x >= 0) || !std::isfinite(x)) return false;
  }
  return s.regularization > 0 && s.k_regularization > 0;
}

// H += 2w DᵀD, D = [.. +v_a .. −v_b ..] on the columns of the block starting at `block`
// (‖f_a − f_b‖², Eq. 4.23).
void AddBalance(const FdqpInput& in, const FdqpLayout& layout, int block, double w, int a, int b,
                Eigen::MatrixXd& H) {
  if (a < 0 || b < 0 || a == b || w == 0) return;
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(3, layout.size());
  const auto& va = in.contacts[a].vertices;
  const auto& vb = in.contacts[b].vertices;
  D.middleCols(block + layout.offset[a], va.cols()) = va;
  D.middleCols(block + layout.offset[b], vb.cols()) -= vb;
  H.noalias() += 2 * w * D.transpose() * D;
}

}  // namespace

qp::QpProblem BuildFdqp(const FdqpInput& in, const FdqpSettings& s, FdqpLayout* layout_out,
                        bool* valid) {
  if (valid) *valid = false;
  if (!InputValid(in, s)) return {};
  FdqpLayout layout;
  for (const ContactPolytope& c : in.contacts) {
    layout.offset.push_back(layout.vertices);
    layout.vertices += static_cast<int>(c.vertices.cols());
  }
  layout.with_momentum = in.velocity.norm() >= s.min_velocity;
  const int n = layout.size(), V = layout.vertices, nc = static_cast<int>(in.contacts.size());

  qp::QpProblem p;
  p.H = Eigen::MatrixXd::Zero(n, n);
  p.g = Eigen::VectorXd::Zero(n);
  p.H.diagonal().head(layout.with_momentum ? 2 * V : V).setConstant(s.regularization);
  for (const auto& [a, b] : s.gravity_pairs) {
    AddBalance(in, layout, 0, s.gravity_balance_weight, Find(in, a), Find(in, b), p.H);
  }
  if (layout.with_momentum) {
    for (const auto& [a, b] : s.momentum_pairs) {
      AddBalance(in, layout, V, s.momentum_balance_weight, Find(in, a), Find(in, b), p.H);
    }
    p.H(layout.k(), layout.k()) = s.k_regularization;
    p.g[layout.k()] = -s.k_weight;  // Maximize k (Eq. 4.23, third term).
  }

  // Eq. 4.17 (rows 0..2) and 4.18 (rows 3..5).
  p.A_eq = Eigen::MatrixXd::Zero(layout.with_momentum ? 6 : 3, n);
  p.b_eq = Eigen::VectorXd::Zero(p.A_eq.rows());
  for (int c = 0; c < nc; ++c) {
    const auto& v = in.contacts[c].vertices;
    p.A_eq.block(0, layout.alpha_g(c), 3, v.cols()) = v;
    if (layout.with_momentum) p.A_eq.block(3, layout.alpha_a(c), 3, v.cols()) = v;
  }
  p.b_eq.head(3) = -in.mass * in.gravity;
  if (layout.with_momentum) p.A_eq.block(3, layout.k(), 3, 1) = in.mass * in.velocity;

  // Eq. 4.19, one row per contact.
  p.C = Eigen::MatrixXd::Zero(nc, n);
  for (int c = 0; c < nc; ++c) {
    const int nv = static_cast<int>(in.contacts[c].vertices.cols());
    p.C.block(c, layout.alpha_g(c), 1, nv).setOnes();
    if (layout.with_momentum) p.C.block(c, layout.alpha_a(c), 1, nv).setOnes();
  }
  p.c_lower = Eigen::VectorXd::Constant(nc, -kInf);
  p.c_upper = Eigen::VectorXd::Ones(nc);

  // Eq. 4.20–4.22 (α ≤ 1 is implied by 4.19: no upper bounds).
  p.x_lower = Eigen::VectorXd::Zero(n);
  p.x_upper = Eigen::VectorXd::Constant(n, kInf);

  if (layout_out) *layout_out = layout;
  if (valid) *valid = true;
  return p;
}

FdqpResult ReadFdqpSolution(const FdqpInput& in, const FdqpSettings& s, const FdqpLayout& layout,
                            const Eigen::VectorXd& z) {
  FdqpResult out;
  out.status = qp::QpStatus::kOptimal;
  const int nc = static_cast<int>(in.contacts.size());
  const double share = 1.0 / nc;
  out.k = layout.with_momentum ? std::max(z[layout.k()], 0.0) : 0.0;
  out.momentum_split = layout.with_momentum && out.k > s.min_k;
  for (int c = 0; c < nc; ++c) {
    const ContactPolytope& contact = in.contacts[c];
    const int nv = static_cast<int>(contact.vertices.cols());
    ContactShare cs;
    cs.name = contact.name;
    cs.alpha_g = z.segment(layout.alpha_g(c), nv);
    cs.alpha_a = layout.with_momentum ? z.segment(layout.alpha_a(c), nv).eval()
                                      : Eigen::VectorXd::Zero(nv).eval();
    cs.gravity_force = contact.vertices * cs.alpha_g;
    cs.momentum_force = contact.vertices * cs.alpha_a;
    cs.gravity = -cs.gravity_force / in.mass;                                           // Eq. 4.24.
    cs.velocity = out.momentum_split ? (-cs.momentum_force / (out.k * in.mass)).eval()  // Eq. 4.25.
                                     : (share * in.velocity).eval();
    out.contacts.push_back(std::move(cs));
  }
  return out;
}

FdqpResult SolveFdqp(const FdqpInput& in, const FdqpSettings& s, qp::QpSolver& solver) {
  FdqpLayout layout;
  bool valid = false;
  const qp::QpProblem p = BuildFdqp(in, s, &layout, &valid);
  FdqpResult out;
  qp::QpResult r;
  if (!valid) {
    out.status = qp::QpStatus::kInvalidProblem;
  } else {
    bool relaxed = false;  // Eq. 4.17 as a cost (gravity_relax_weight).
    r = qp::SolveRelaxing(solver, p, {0, 3, s.gravity_relax_weight, 0}, &relaxed);
    if (r.ok() && r.x.size() == layout.size() && r.x.allFinite()) {
      out = ReadFdqpSolution(in, s, layout, r.x);
      out.objective = r.objective;
      out.gravity_relaxed = relaxed;
    } else {
      out.status = r.ok() ? qp::QpStatus::kNumericalError : r.status;
    }
    out.iterations = r.iterations;
    out.solve_time_ms = r.solve_time_ms;
  }
  if (!out.ok()) {
    // Finite placeholders (see the header).
    out.k = 0;
    out.momentum_split = false;
    out.contacts.clear();
    const double share = in.contacts.empty() ? 0.0 : 1.0 / in.contacts.size();
    for (const ContactPolytope& contact : in.contacts) {
      ContactShare cs;
      cs.name = contact.name;
      const Eigen::Index nv = contact.vertices.cols();
      cs.alpha_g = Eigen::VectorXd::Zero(nv);
      cs.alpha_a = Eigen::VectorXd::Zero(nv);
      if (in.gravity.allFinite()) cs.gravity = share * in.gravity;
      if (in.velocity.allFinite()) cs.velocity = share * in.velocity;
      out.contacts.push_back(std::move(cs));
    }
  }
  return out;
}

namespace {

bool HalfspaceInputValid(const FdqpHalfspaceInput& in, const FdqpSettings& s) {
  if (in.contacts.empty() || !(in.mass > 0) || !std::isfinite(in.mass) || !in.gravity.allFinite() ||
      !in.velocity.allFinite()) {
    return false;
  }
  for (const ContactHalfspaces& c : in.contacts)
    if (c.G.rows() == 0 || c.G.rows() != c.h.size() || !c.G.allFinite() || !c.h.allFinite())
      return false;
  const double w[] = {s.k_weight, s.gravity_balance_weight, s.momentum_balance_weight,
                      s.regularization, s.k_regularization};
  for (double x : w)
    if (!(x >= 0) || !std::isfinite(x)) return false;
  return s.regularization > 0 && s.k_regularization > 0;
}

/// Offsets of contact c's block: f^g, f^a (with momentum), β^g, β^a.
struct HalfspaceLayout {
  bool with_momentum = true;
  int block() const { return with_momentum ? 8 : 4; }
  int fg(int c) const { return block() * c; }
  int fa(int c) const { return block() * c + 3; }
  int bg(int c) const { return block() * c + (with_momentum ? 6 : 3); }
  int ba(int c) const { return block() * c + 7; }
  int k(int nc) const { return block() * nc; }
  int size(int nc) const { return block() * nc + (with_momentum ? 1 : 0); }
};

// H += 2w (e_a − e_b)(e_a − e_b)ᵀ ⊗ I₃ on the 3-vectors at columns a and b (‖f_a − f_b‖²).
void AddForceBalance(int a, int b, double w, Eigen::MatrixXd& H) {
  for (int i = 0; i < 3; ++i) {
    H(a + i, a + i) += 2 * w;
    H(b + i, b + i) += 2 * w;
    H(a + i, b + i) -= 2 * w;
    H(b + i, a + i) -= 2 * w;
  }
}

}  // namespace

qp::QpProblem BuildFdqpHalfspaces(const FdqpHalfspaceInput& in, const FdqpSettings& s,
                                  bool* valid) {
  if (valid) *valid = false;
  if (!HalfspaceInputValid(in, s)) return {};
  HalfspaceLayout L;
  L.with_momentum = in.velocity.norm() >= s.min_velocity;
  const int nc = static_cast<int>(in.contacts.size()), n = L.size(nc);
  double F = 1;  // The force scale of the regularization.
  for (const ContactHalfspaces& c : in.contacts) F = std::max(F, c.h.cwiseAbs().maxCoeff());

  qp::QpProblem p;
  p.H = Eigen::MatrixXd::Zero(n, n);
  p.g = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < nc; ++c) {
    for (int i = 0; i < 3; ++i) p.H(L.fg(c) + i, L.fg(c) + i) = s.regularization / (F * F);
    p.H(L.bg(c), L.bg(c)) = s.regularization;
    if (L.with_momentum) {
      for (int i = 0; i < 3; ++i) p.H(L.fa(c) + i, L.fa(c) + i) = s.regularization / (F * F);
      p.H(L.ba(c), L.ba(c)) = s.regularization;
    }
  }
  const auto find = [&](const std::string& name) {
    for (int c = 0; c < nc; ++c)
      if (in.contacts[static_cast<size_t>(c)].name == name) return c;
    return -1;
  };
  for (const auto& [a, b] : s.gravity_pairs) {  // Eq. 4.23.
    const int ia = find(a), ib = find(b);
    if (ia >= 0 && ib >= 0 && ia != ib && s.gravity_balance_weight > 0)
      AddForceBalance(L.fg(ia), L.fg(ib), s.gravity_balance_weight, p.H);
  }
  if (L.with_momentum) {
    for (const auto& [a, b] : s.momentum_pairs) {
      const int ia = find(a), ib = find(b);
      if (ia >= 0 && ib >= 0 && ia != ib && s.momentum_balance_weight > 0)
        AddForceBalance(L.fa(ia), L.fa(ib), s.momentum_balance_weight, p.H);
    }
    p.H(L.k(nc), L.k(nc)) = s.k_regularization;
    p.g[L.k(nc)] = -s.k_weight;  // Maximize k.
  }

  // Eq. 4.17 (rows 0..2): Σ f^g = −M g; Eq. 4.18 (rows 3..5): Σ f^a + k M ṡ⁰ = 0.
  p.A_eq = Eigen::MatrixXd::Zero(L.with_momentum ? 6 : 3, n);
  p.b_eq = Eigen::VectorXd::Zero(p.A_eq.rows());
  for (int c = 0; c < nc; ++c) {
    p.A_eq.block(0, L.fg(c), 3, 3).setIdentity();
    if (L.with_momentum) p.A_eq.block(3, L.fa(c), 3, 3).setIdentity();
  }
  p.b_eq.head(3) = -in.mass * in.gravity;
  if (L.with_momentum) p.A_eq.block(3, L.k(nc), 3, 1) = in.mass * in.velocity;

  // The perspective of each polytope (Eq. 4.8 scaled by β), then β^g + β^a ≤ 1 (Eq. 4.19).
  int rows = 0;
  for (const ContactHalfspaces& c : in.contacts)
    rows += static_cast<int>(c.G.rows()) * (L.with_momentum ? 2 : 1) + 1;
  p.C = Eigen::MatrixXd::Zero(rows, n);
  p.c_lower = Eigen::VectorXd::Constant(rows, -kInf);
  p.c_upper = Eigen::VectorXd::Zero(rows);
  int r = 0;
  for (int c = 0; c < nc; ++c) {
    const ContactHalfspaces& h = in.contacts[static_cast<size_t>(c)];
    const int m = static_cast<int>(h.G.rows());
    p.C.block(r, L.fg(c), m, 3) = h.G;
    p.C.block(r, L.bg(c), m, 1) = -h.h;
    r += m;
    if (L.with_momentum) {
      p.C.block(r, L.fa(c), m, 3) = h.G;
      p.C.block(r, L.ba(c), m, 1) = -h.h;
      r += m;
    }
    p.C(r, L.bg(c)) = 1;
    if (L.with_momentum) p.C(r, L.ba(c)) = 1;
    p.c_upper[r++] = 1;
  }
  // Eq. 4.20–4.22 on β and k; the forces are free.
  p.x_lower = Eigen::VectorXd::Constant(n, -kInf);
  p.x_upper = Eigen::VectorXd::Constant(n, kInf);
  for (int c = 0; c < nc; ++c) {
    p.x_lower[L.bg(c)] = 0;
    if (L.with_momentum) p.x_lower[L.ba(c)] = 0;
  }
  if (L.with_momentum) p.x_lower[L.k(nc)] = 0;
  if (valid) *valid = true;
  return p;
}

FdqpResult SolveFdqpHalfspaces(const FdqpHalfspaceInput& in, const FdqpSettings& s,
                               qp::QpSolver& solver) {
  bool valid = false;
  const qp::QpProblem p = BuildFdqpHalfspaces(in, s, &valid);
  FdqpResult out;
  const int nc = static_cast<int>(in.contacts.size());
  HalfspaceLayout L;
  L.with_momentum = in.velocity.norm() >= s.min_velocity;
  qp::QpResult r;
  if (!valid) {
    out.status = qp::QpStatus::kInvalidProblem;
  } else {
    r = qp::SolveRelaxing(solver, p, {0, 3, s.gravity_relax_weight, 0}, &out.gravity_relaxed);
    out.iterations = r.iterations;
    out.solve_time_ms = r.solve_time_ms;
    out.status = r.ok() && r.x.size() == L.size(nc) && r.x.allFinite()
                     ? qp::QpStatus::kOptimal
                     : (r.ok() ? qp::QpStatus::kNumericalError : r.status);
  }
  const double share = nc > 0 ? 1.0 / nc : 0.0;
  if (out.ok()) {
    out.objective = r.objective;
    out.k = L.with_momentum ? std::max(r.x[L.k(nc)], 0.0) : 0.0;
    out.momentum_split = L.with_momentum && out.k > s.min_k;
  }
  for (int c = 0; c < nc; ++c) {
    ContactShare cs;
    cs.name = in.contacts[static_cast<size_t>(c)].name;
    if (out.ok()) {
      cs.gravity_force = r.x.segment<3>(L.fg(c));
      if (L.with_momentum) cs.momentum_force = r.x.segment<3>(L.fa(c));
      cs.gravity = -cs.gravity_force / in.mass;  // Eq. 4.24.
      cs.velocity = out.momentum_split
                        ? (-cs.momentum_force / (out.k * in.mass)).eval()  // Eq. 4.25.
                        : (share * in.velocity).eval();
    } else {  // Finite placeholders (see SolveFdqp).
      if (in.gravity.allFinite()) cs.gravity = share * in.gravity;
      if (in.velocity.allFinite()) cs.velocity = share * in.velocity;
    }
    out.contacts.push_back(std::move(cs));
  }
  return out;
}

}  // namespace ukemi::preview
