#include "controller/gains/adaptive_qp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/model/robot_model.h"

namespace ukemi::gains {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// A stiffness floor (monotone, near a limit) keeps K e within this share of τ̄: B ė keeps some
/// of the torque row.
constexpr double kTorqueShare = 0.9;

[[noreturn]] void Fail(const std::string& what) {
  throw std::invalid_argument("AdaptiveQp::Build: " + what);
}

void CheckSize(const Eigen::VectorXd& v, int expected, const char* name, bool may_be_empty) {
  if (v.size() == expected || (may_be_empty && v.size() == 0)) return;
  Fail(std::string(name) + " has " + std::to_string(v.size()) + " entries, expected " +
       std::to_string(expected) + " (num_joints)" + (may_be_empty ? " or none" : ""));
}

double PerJoint(double scalar, const Eigen::VectorXd& per_joint, int joint) {
  return per_joint.size() > 0 ? per_joint(joint) : scalar;
}

}  // namespace

AdaptiveProblem AdaptiveQp::Build(const RobotModel& model,
                                  const std::vector<const tasks::Task*>& tasks,
                                  const std::vector<wbc::SupportContact>& contacts,
                                  const std::vector<int>& selected, const Eigen::VectorXd& q_ref,
                                  const Eigen::VectorXd& qd_ref, const NonSelectedServos& others,
                                  const PreviousGains& previous) const {
  const AdaptiveQpSettings& s = settings_;
  const int nv = model.nv(), nj = model.num_joints(), off = model.joint_velocity_offset();
  CheckSize(q_ref, nj, "q_ref", false);
  CheckSize(qd_ref, nj, "qd_ref", false);
  CheckSize(s.max_stiffness_per_joint, nj, "max_stiffness_per_joint", true);
  CheckSize(s.max_damping_per_joint, nj, "max_damping_per_joint", true);
  CheckSize(others.K, nj, "NonSelectedServos::K", true);
  CheckSize(others.B, nj, "NonSelectedServos::B", others.K.size() == 0);
  CheckSize(previous.K, nj, "PreviousGains::K", true);
  CheckSize(previous.B, nj, "PreviousGains::B", previous.K.size() == 0);
  CheckSize(s.limit_stiffness, nj, "limit_stiffness", true);
  if (!(s.dt > 0)) Fail("dt = " + std::to_string(s.dt) + ", must be > 0");
  if (s.generators < 1) Fail("generators = " + std::to_string(s.generators) + ", must be ≥ 1");
  std::vector<int> slot(static_cast<size_t>(nj), -1);  // Joint → index in K, B.
  for (size_t i = 0; i < selected.size(); ++i) {
    const int j = selected[i];
    if (j < 0 || j >= nj)
      Fail("selected joint " + std::to_string(j) + " outside [0, " + std::to_string(nj) + ")");
    if (slot[static_cast<size_t>(j)] >= 0) Fail("joint " + std::to_string(j) + " selected twice");
    slot[static_cast<size_t>(j)] = static_cast<int>(i);
  }
  const bool servo_law = others.K.size() > 0;

  // The task cost Σ w_k E_k, the friction-cone generators and the Eq. 3.22 rows are the
  // pre-impact QP's: built by it (no tasks' weights change, no limits, no torque rows), then
  // extended with the columns of K and B.
  wbc::WbcSettings ws;
  ws.dt = s.dt;
  ws.lambda_weight = 2 * s.lambda_weight;  // Eq. 3.25: w_λ‖λ‖², wbc's is ½w_λ‖λ‖².
  ws.regularization = s.regularization;
  ws.generators = s.generators;
  ws.torque_limits = false;
  const wbc::WbcProblem w = wbc::WholeBodyQp(ws).Build(model, tasks, contacts, {});
  int num_points = 0;
  for (const wbc::SupportContact& sc : contacts) num_points += static_cast<int>(sc.points_W.size());
  const int num_contacts = static_cast<int>(contacts.size());
  if (w.nv != nv || w.num_equalities != off + 2 * num_contacts || w.num_inequalities != num_points)
    throw std::logic_error("AdaptiveQp: the row layout of wbc::WholeBodyQp changed");

  const int nl = w.num_lambda, ns = static_cast<int>(selected.size()), n = nv + nl + 2 * ns;
  AdaptiveProblem out;
  out.nv = nv;
  out.num_lambda = nl;
  out.num_selected = ns;
  out.selected = selected;
  out.generator_points = w.generator_points;
  out.generator_dirs = w.generator_dirs;
  for (const wbc::SupportContact& sc : contacts)
    out.generator_frames.insert(out.generator_frames.end(), sc.points_W.size() * s.generators,
                                sc.frame);
  const int k0 = out.stiffness_offset(), b0 = out.damping_offset();

  const Eigen::VectorXd e_all = q_ref - model.joint_q(), ed_all = qd_ref - model.joint_qd();
  const Eigen::VectorXd& effort = model.joint_effort();
  out.e.resize(ns);
  out.ed.resize(ns);
  out.max_torque.resize(ns);
  for (int i = 0; i < ns; ++i) {
    const int j = selected[static_cast<size_t>(i)];
    out.e(i) = e_all(j);
    out.ed(i) = ed_all(j);
    out.max_torque(i) = effort(j);
  }

  qp::QpProblem& qp = out.qp;
  qp.H = Eigen::MatrixXd::Zero(n, n);
  qp.g = Eigen::VectorXd::Zero(n);
  qp.H.topLeftCorner(nv + nl, nv + nl) = w.qp.H;
  qp.g.head(nv + nl) = w.qp.g;
  qp.H.diagonal().segment(k0, ns).array() += 2 * s.stiffness_weight;  // Eq. 3.25: w_K‖K‖²
  qp.H.diagonal().segment(b0, ns).array() += 2 * s.damping_weight;    // Eq. 3.25: w_B‖B‖²
  if (s.gain_rate_weight > 0 && previous.K.size() == nj) {
    // Ours: w_Δ‖K − K_prev‖² + w_Δ‖B − B_prev‖² (gains that do not jump between ticks).
    for (int i = 0; i < ns; ++i) {
      const int j = selected[static_cast<size_t>(i)];
      qp.H(k0 + i, k0 + i) += 2 * s.gain_rate_weight;
      qp.H(b0 + i, b0 + i) += 2 * s.gain_rate_weight;
      qp.g(k0 + i) -= 2 * s.gain_rate_weight * previous.K(j);
      qp.g(b0 + i) -= 2 * s.gain_rate_weight * previous.B(j);
    }
  }

  // H, c and JᵀG (nv × nl, in wbc's generator order) as the whole-body QP built them.
  const Eigen::MatrixXd& M = w.mass;
  const Eigen::VectorXd& c = w.bias;
  const Eigen::MatrixXd& JtG = w.generator_forces;

  int num_servo = 0, num_selected_torque = 0, num_other_torque = 0;
  for (int j = 0; j < nj; ++j) {
    const int i = slot[static_cast<size_t>(j)];
    const bool limited = s.torque_limits && std::isfinite(effort(j));
    if (i >= 0) {
      num_selected_torque += limited && (out.e(i) != 0 || out.ed(i) != 0);
    } else if (servo_law) {
      ++num_servo;
    } else {
      num_other_torque += limited;
    }
  }
  const int m_eq = off + ns + 2 * num_contacts + num_servo;
  const int m_in = num_selected_torque + num_other_torque + num_points;
  qp.A_eq = Eigen::MatrixXd::Zero(m_eq, n);
  qp.b_eq = Eigen::VectorXd::Zero(m_eq);
  qp.C = Eigen::MatrixXd::Zero(m_in, n);
  qp.c_lower = Eigen::VectorXd::Zero(m_in);
  qp.c_upper = Eigen::VectorXd::Zero(m_in);
  auto eom_row = [&](Eigen::MatrixXd& A, int row, int r) {
    A.row(row).head(nv) = M.row(r);
    A.row(row).segment(nv, nl) = -JtG.row(r);
  };

  int r = 0;
  // Eq. 3.9, unactuated rows: H_b q̈ + c_b − (JᵀGλ)_b = 0.
  for (; r < off; ++r) {
    eom_row(qp.A_eq, r, r);
    qp.b_eq(r) = -c(r);
  }
  // Eq. 3.26, selected rows: H_S q̈ + c_S − (JᵀGλ)_S − K∘e_S − B∘ė_S = 0.
  for (int i = 0; i < ns; ++i, ++r) {
    const int j = selected[static_cast<size_t>(i)];
    eom_row(qp.A_eq, r, off + j);
    qp.A_eq(r, k0 + i) = -out.e(i);
    qp.A_eq(r, b0 + i) = -out.ed(i);
    qp.b_eq(r) = -c(off + j);
  }
  // Eq. 3.22, tangential rows (λ columns are zero there).
  out.num_contacts = num_contacts;
  out.no_slip_row = r;
  qp.A_eq.block(r, 0, 2 * num_contacts, nv + nl) = w.qp.A_eq.bottomRows(2 * num_contacts);
  qp.b_eq.segment(r, 2 * num_contacts) = w.qp.b_eq.tail(2 * num_contacts);
  r += 2 * num_contacts;
  // Non-selected joints held by their own servos: τ_j = clamp(K_j e_j + B_j ė_j, ±τ̄_j).
  if (servo_law) {
    for (int j = 0; j < nj; ++j) {
      if (slot[static_cast<size_t>(j)] >= 0) continue;
      double tau = others.K(j) * e_all(j) + others.B(j) * ed_all(j);
      if (std::isfinite(effort(j))) tau = std::clamp(tau, -effort(j), effort(j));
      eom_row(qp.A_eq, r, off + j);
      qp.b_eq(r++) = tau - c(off + j);
    }
  }

  r = 0;
  if (s.torque_limits) {
    // Eq. 3.26, −τ̄_S ≤ K∘e_S + B∘ė_S ≤ τ̄_S (a row with e = ė = 0 is 0 ≤ τ̄: left out).
    for (int i = 0; i < ns; ++i) {
      if (!std::isfinite(out.max_torque(i)) || (out.e(i) == 0 && out.ed(i) == 0)) continue;
      qp.C(r, k0 + i) = out.e(i);
      qp.C(r, b0 + i) = out.ed(i);
      qp.c_lower(r) = -out.max_torque(i);
      qp.c_upper(r++) = out.max_torque(i);
    }
    // Eq. 3.26, −τ̄_NS ≤ H_NS q̈ + c_NS − (JᵀGλ)_NS ≤ τ̄_NS.
    for (int j = 0; j < nj && !servo_law; ++j) {
      if (slot[static_cast<size_t>(j)] >= 0 || !std::isfinite(effort(j))) continue;
      eom_row(qp.C, r, off + j);
      qp.c_lower(r) = -effort(j) - c(off + j);
      qp.c_upper(r++) = effort(j) - c(off + j);
    }
  }
  out.num_torque_rows = r;
  // Eq. 3.22, normal rows of each contact point.
  qp.C.block(r, 0, num_points, nv + nl) = w.qp.C;
  qp.c_lower.segment(r, num_points) = w.qp.c_lower;
  qp.c_upper.segment(r, num_points) = w.qp.c_upper;
  out.num_equalities = m_eq;
  out.num_inequalities = m_in;

  // Eq. 3.24: q̈ within its bounds (joints only), λ ≥ 0, 0 ≤ K ≤ K̄, 0 ≤ B ≤ B̄.
  qp.x_lower = Eigen::VectorXd::Constant(n, -kInf);
  qp.x_upper = Eigen::VectorXd::Constant(n, kInf);
  qp.x_lower.segment(off, nj).setConstant(-s.max_joint_acceleration);
  qp.x_upper.segment(off, nj).setConstant(s.max_joint_acceleration);
  qp.x_lower.segment(nv, nl + 2 * ns).setZero();
  for (int i = 0; i < ns; ++i) {
    const int j = selected[static_cast<size_t>(i)];
    qp.x_upper(k0 + i) = PerJoint(s.max_stiffness, s.max_stiffness_per_joint, j);
    qp.x_upper(b0 + i) = PerJoint(s.max_damping, s.max_damping_per_joint, j);
  }
  if (s.monotone_stiffness && previous.K.size() == nj) {
    // Ours (not Eq. 3.24's): K_j ≥ K_j,prev, so that after its impact a joint's stiffness rises
    // to the constant that holds the robot's weight (Fig. 3.11d, 3.13a) and never falls back;
    // held down to 0.9 τ̄/|e| where K_prev |e| would exceed the torque limit (Eq. 3.26).
    for (int i = 0; i < ns; ++i) {
      const int j = selected[static_cast<size_t>(i)];
      double lo = previous.K(j);
      if (std::isfinite(effort(j)) && out.e(i) != 0)
        lo = std::min(lo, kTorqueShare * effort(j) / std::abs(out.e(i)));
      qp.x_lower(k0 + i) = std::clamp(lo, 0.0, qp.x_upper(k0 + i));
    }
  }
  if (s.limit_stiffness.size() == nj) {
    // A joint that braking at ā = ½ (τ̄ − |c|)/H_jj (its own inertia, armature included) could
    // no longer stop short of the band before a limit keeps K_lim: its servo then pushes away from
    // the limit with the torque it has, where K → 0 let the impact drive it into its stop.
    const Eigen::VectorXd &q = model.joint_q(), &qd = model.joint_qd();
    for (int i = 0; i < ns; ++i) {
      const int j = selected[static_cast<size_t>(i)];
      const double inertia = M(off + j, off + j);
      if (!std::isfinite(effort(j)) || inertia <= 0 || out.e(i) == 0) continue;
      const double brake = std::max(1.0, 0.5 * (effort(j) - std::abs(c(off + j))) / inertia);
      const bool up = qd(j) > 0;  // Heading for the upper limit.
      const double d = up ? model.joint_upper()(j) - q(j) : q(j) - model.joint_lower()(j);
      if (!std::isfinite(d) || d > s.limit_band + qd(j) * qd(j) / (2 * brake)) continue;
      if (up == (out.e(i) > 0)) continue;  // K e would push it toward that limit.
      qp.x_lower(k0 + i) =
          std::min({s.limit_stiffness(j), kTorqueShare * effort(j) / std::abs(out.e(i)),
                    qp.x_upper(k0 + i)});
    }
  }
  if (s.joint_limit_horizon > 0) {
    // Not the thesis's (§3.3.2 keeps limits out of the constraints): the selected joints' q̈
    // bounded so that q + q̇h + ½q̈h² stays within [lo, hi] over the horizon h. A joint already
    // past a limit gets the bound that brings it back; lo ≤ hi keeps the box non-empty.
    const double h = s.joint_limit_horizon;
    const Eigen::VectorXd q = model.joint_q(), qd = model.joint_qd();
    for (int j : selected) {
      const double lo = model.joint_lower()(j), hi = model.joint_upper()(j);
      const double drift = q(j) + qd(j) * h;
      const double a_lo = std::isfinite(lo) ? 2 * (lo - drift) / (h * h) : -kInf;
      const double a_hi = std::isfinite(hi) ? 2 * (hi - drift) / (h * h) : kInf;
      double& x_lo = qp.x_lower(off + j);
      double& x_hi = qp.x_upper(off + j);
      if (a_hi < x_lo) {  // The limit needs more than the q̈ bound allows: the limit wins.
        x_lo = x_hi = a_hi;
      } else if (a_lo > x_hi) {
        x_lo = x_hi = a_lo;
      } else {
        x_lo = std::max(x_lo, a_lo);
        x_hi = std::min(x_hi, a_hi);
      }
    }
  }
  return out;
}

AdaptiveGains AdaptiveQp::Decode(const RobotModel& model, const AdaptiveProblem& p,
                                 const Eigen::VectorXd& x) {
  AdaptiveGains out;
  out.qdd = x.segment(model.joint_velocity_offset(), model.num_joints());
  out.lambda = x.segment(p.lambda_offset(), p.num_lambda);
  out.K = x.segment(p.stiffness_offset(), p.num_selected);
  out.B = x.segment(p.damping_offset(), p.num_selected);
  out.tau = p.e.cwiseProduct(out.K) + p.ed.cwiseProduct(out.B);  // Eq. 3.28
  return out;
}

std::vector<int> SelectImpactJoints(const RobotModel& model,
                                    const std::vector<std::string>& frames) {
  const int nj = model.num_joints(), off = model.joint_velocity_offset();
  std::vector<bool> on_chain(static_cast<size_t>(nj), false);
  for (const std::string& frame : frames) {
    if (!model.HasFrame(frame))
      throw std::invalid_argument("SelectImpactJoints: no frame '" + frame + "' in the model");
    for (const Eigen::Vector3d& p_F : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0),
                                       Eigen::Vector3d(0, 0.1, 0), Eigen::Vector3d(0, 0, 0.1)}) {
      const Eigen::MatrixXd J = model.PointJacobian(frame, p_F);
      for (int j = 0; j < nj; ++j)
        if (J.col(off + j).norm() > 1e-12) on_chain[static_cast<size_t>(j)] = true;
    }
  }
  std::vector<int> out;
  for (int j = 0; j < nj; ++j)
    if (on_chain[static_cast<size_t>(j)]) out.push_back(j);
  return out;
}

}  // namespace ukemi::gains
