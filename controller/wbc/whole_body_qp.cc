#include "controller/wbc/whole_body_qp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/model/robot_model.h"

namespace ukemi::wbc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Closest points of segments p1–q1 and p2–q2 (parameters s, t in [0, 1]).
void ClosestOnSegments(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                       const Eigen::Vector3d& p2, const Eigen::Vector3d& q2, double& s, double& t) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double eps = 1e-12;
  if (a <= eps && e <= eps) {
    s = t = 0;
    return;
  }
  if (a <= eps) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
    return;
  }
  const double c = d1.dot(r);
  if (e <= eps) {
    t = 0;
    s = std::clamp(-c / a, 0.0, 1.0);
    return;
  }
  const double b = d1.dot(d2), denom = a * e - b * b;
  s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1) {
    t = 1;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
}

/// The damped bound on the speed toward a limit at distance d (≤ 0: no bound needed yet).
double DampedSpeed(double d, double interaction, double safety, double damping) {
  return -damping * (d - safety) / (interaction - safety);
}

}  // namespace

double CapsuleDistance(const RobotModel& model, const Capsule& a, const Capsule& b,
                       Eigen::Vector3d* p_a, Eigen::Vector3d* p_b) {
  const Eigen::Vector3d a0 = model.PointPosition(a.frame, a.a),
                        a1 = model.PointPosition(a.frame, a.b);
  const Eigen::Vector3d b0 = model.PointPosition(b.frame, b.a),
                        b1 = model.PointPosition(b.frame, b.b);
  double s = 0, t = 0;
  ClosestOnSegments(a0, a1, b0, b1, s, t);
  const Eigen::Vector3d ca = a0 + s * (a1 - a0), cb = b0 + t * (b1 - b0);
  if (p_a) *p_a = ca;
  if (p_b) *p_b = cb;
  return (ca - cb).norm() - a.radius - b.radius;
}

Eigen::Vector3d PointInFrame(const RobotModel& model, const std::string& frame,
                             const Eigen::Vector3d& p_W) {
  return model.FrameRotation(frame).transpose() *
         (p_W - model.PointPosition(frame, Eigen::Vector3d::Zero()));
}

void SurfaceTangents(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  const Eigen::Vector3d seed =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  t1 = n.cross(seed).normalized();
  t2 = n.cross(t1);
}

WbcProblem WholeBodyQp::Build(const RobotModel& model, const std::vector<const tasks::Task*>& tasks,
                              const std::vector<SupportContact>& contacts,
                              const std::vector<CollisionPair>& collisions) const {
  const WbcSettings& s = settings_;
  const int nv = model.nv(), nj = model.num_joints(), off = model.joint_velocity_offset();
  const Eigen::VectorXd v = model.generalized_velocity();
  WbcProblem out;
  out.nv = nv;

  // Friction-cone generators of every contact point: n ± μ t_i, normalized.
  std::vector<Eigen::MatrixXd> point_J;  // Per contact point, 3 × nv.
  std::vector<Eigen::Vector3d> point_Jdv;
  std::vector<int> point_contact;
  for (size_t c = 0; c < contacts.size(); ++c) {
    const SupportContact& sc = contacts[c];
    Eigen::Vector3d t1, t2;
    SurfaceTangents(sc.normal_W, t1, t2);
    for (const Eigen::Vector3d& p : sc.points_W) {
      const Eigen::Vector3d p_F = PointInFrame(model, sc.frame, p);
      point_J.push_back(model.PointJacobian(sc.frame, p_F));
      point_Jdv.push_back(model.PointJdotV(sc.frame, p_F));
      point_contact.push_back(static_cast<int>(c));
      for (int g = 0; g < s.generators; ++g) {
        const double angle = 2 * M_PI * g / s.generators;
        const Eigen::Vector3d dir =
            (sc.normal_W + sc.friction * (std::cos(angle) * t1 + std::sin(angle) * t2))
                .normalized();
        out.generator_points.push_back(p);
        out.generator_dirs.push_back(dir);
      }
    }
  }
  const int nl = static_cast<int>(out.generator_dirs.size());
  out.num_lambda = nl;
  const int n = nv + nl;

  // JᵀG: generalized force of each generator (nv × nl).
  out.generator_forces.resize(nv, nl);
  Eigen::MatrixXd& JtG = out.generator_forces;
  for (int k = 0; k < nl; ++k) {
    const int point = k / s.generators;
    JtG.col(k) = point_J[static_cast<size_t>(point)].transpose() *
                 out.generator_dirs[static_cast<size_t>(k)];
  }

  qp::QpProblem& qp = out.qp;
  qp.H = Eigen::MatrixXd::Zero(n, n);
  qp.g = Eigen::VectorXd::Zero(n);
  // Σ_k w_k E_k, E_k = ½‖S(J q̈ − a*)‖² with a* = k_p ϑ − k_v J q̇ − J̇q̇ (Eq. 3.1).
  for (const tasks::Task* task : tasks) {
    if (task->weight <= 0) continue;
    const tasks::TaskTerms t = task->Evaluate(model);
    const Eigen::VectorXd a = task->DesiredAcceleration(t, v);
    Eigen::VectorXd w = Eigen::VectorXd::Constant(t.error.size(), task->weight);
    if (task->dim_weight.size() == t.error.size()) w = w.cwiseProduct(task->dim_weight);
    const Eigen::MatrixXd WJ = w.asDiagonal() * t.J;
    qp.H.topLeftCorner(nv, nv).noalias() += t.J.transpose() * WJ;
    qp.g.head(nv).noalias() -= WJ.transpose() * a;
  }
  qp.H.topLeftCorner(nv, nv).diagonal().array() += s.regularization;
  if (nl > 0) qp.H.bottomRightCorner(nl, nl).diagonal().array() += s.lambda_weight;  // w_λ‖λ‖²

  out.mass = model.MassMatrix();
  out.bias = model.Bias();
  const Eigen::MatrixXd& M = out.mass;
  const Eigen::VectorXd& c = out.bias;
  std::vector<Eigen::RowVectorXd> eq_rows, in_rows;
  std::vector<double> eq_rhs, in_lo, in_hi;
  // Eq. 1.1 / 3.9, unactuated (floating-base) rows: H_b q̈ + c_b = (JᵀGλ)_b.
  for (int r = 0; r < off; ++r) {
    Eigen::RowVectorXd row(n);
    row << M.row(r), -JtG.row(r);
    eq_rows.push_back(row);
    eq_rhs.push_back(-c(r));
  }
  // Joint rows: the torque τ = H_j q̈ + c_j − (JᵀGλ)_j within its limits.
  if (s.torque_limits) {
    const Eigen::VectorXd& effort = model.joint_effort();
    for (int j = 0; j < nj; ++j) {
      if (!std::isfinite(effort(j))) continue;
      Eigen::RowVectorXd row(n);
      row << M.row(off + j), -JtG.row(off + j);
      in_rows.push_back(row);
      in_lo.push_back(-effort(j) - c(off + j));
      in_hi.push_back(effort(j) - c(off + j));
    }
  }
  // Eq. 3.22: supporting contacts do not slide (tangential velocity → 0 within ΔT, at the
  // centroid of the body's points) and do not sink (normal velocity of each point ≥ 0 after ΔT).
  {
    size_t point = 0;
    for (const SupportContact& sc : contacts) {
      Eigen::Vector3d t1, t2;
      SurfaceTangents(sc.normal_W, t1, t2);
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const auto& p : sc.points_W) centroid += p;
      centroid /= static_cast<double>(std::max<size_t>(1, sc.points_W.size()));
      const Eigen::Vector3d c_F = PointInFrame(model, sc.frame, centroid);
      const Eigen::MatrixXd Jc = model.PointJacobian(sc.frame, c_F);
      const Eigen::Vector3d jdv = model.PointJdotV(sc.frame, c_F), vc = Jc * v;
      for (const Eigen::Vector3d& t : {t1, t2}) {
        Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n);
        row.head(nv) = t.transpose() * Jc;
        eq_rows.push_back(row);
        eq_rhs.push_back(-t.dot(vc) / s.dt - t.dot(jdv));
      }
      for (size_t k = 0; k < sc.points_W.size(); ++k, ++point) {
        const Eigen::MatrixXd& Jp = point_J[point];
        Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n);
        row.head(nv) = sc.normal_W.transpose() * Jp;
        in_rows.push_back(row);
        in_lo.push_back(-sc.normal_W.dot(Jp * v) / s.dt - sc.normal_W.dot(point_Jdv[point]));
        in_hi.push_back(kInf);
      }
    }
  }
  // Self-collision avoidance: d ≥ d_s through ḋ ≥ −ξ (d − d_s)/(d_i − d_s) once d < d_i.
  for (const CollisionPair& pair : collisions) {
    Eigen::Vector3d pa, pb;
    const double d = CapsuleDistance(model, pair.first, pair.second, &pa, &pb);
    if (d >= s.collision_interaction) continue;
    const Eigen::Vector3d diff = pa - pb;
    if (diff.norm() < 1e-9) continue;  // Axes crossing: no direction to push along.
    const Eigen::Vector3d nrm = diff.normalized();
    const Eigen::Vector3d pa_F = PointInFrame(model, pair.first.frame, pa),
                          pb_F = PointInFrame(model, pair.second.frame, pb);
    const Eigen::MatrixXd J =
        model.PointJacobian(pair.first.frame, pa_F) - model.PointJacobian(pair.second.frame, pb_F);
    const double jdv = nrm.dot(model.PointJdotV(pair.first.frame, pa_F) -
                               model.PointJdotV(pair.second.frame, pb_F));
    const double ddot = nrm.dot(J * v);
    // Closer than the safety distance the pair may not get closer (ḋ ≥ 0); it is not asked to
    // separate within one period. Bodies pressed together by a contact (an arm between the
    // torso and the ground, side_fall at rest) cannot, and asking made the QP infeasible with
    // the torque limits at every tick (193 of side_fall's 284 solves under stiff).
    const double ddot_min = std::min(
        0.0, DampedSpeed(d, s.collision_interaction, s.collision_safety, s.collision_damping));
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n);
    row.head(nv) = nrm.transpose() * J;
    in_rows.push_back(row);
    in_lo.push_back((ddot_min - ddot) / s.dt - jdv);
    in_hi.push_back(kInf);
  }

  auto stack = [n](const std::vector<Eigen::RowVectorXd>& rows) {
    Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), n);
    for (size_t r = 0; r < rows.size(); ++r) A.row(static_cast<Eigen::Index>(r)) = rows[r];
    return A;
  };
  auto vec = [](const std::vector<double>& x) {
    return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())).eval();
  };
  qp.A_eq = stack(eq_rows);
  qp.b_eq = vec(eq_rhs);
  qp.C = stack(in_rows);
  qp.c_lower = vec(in_lo);
  qp.c_upper = vec(in_hi);
  out.num_equalities = static_cast<int>(eq_rows.size());
  out.num_inequalities = static_cast<int>(in_rows.size());

  // Bounds: joint velocity limits and damped joint position limits on q̈; λ ≥ 0.
  qp.x_lower = Eigen::VectorXd::Constant(n, -kInf);
  qp.x_upper = Eigen::VectorXd::Constant(n, kInf);
  const Eigen::VectorXd q = model.joint_q(), qd = model.joint_qd();
  const Eigen::VectorXd &lo = model.joint_lower(), &hi = model.joint_upper(),
                        &vmax = model.joint_velocity_limit();
  const bool per_joint =
      s.joint_limit_interaction.size() == nj && s.joint_limit_safety.size() == nj;
  for (int j = 0; j < nj; ++j) {
    double speed_lo = std::isfinite(vmax(j)) ? -vmax(j) : -kInf;
    double speed_hi = std::isfinite(vmax(j)) ? vmax(j) : kInf;
    const double di = per_joint ? s.joint_limit_interaction(j) : s.limit_interaction;
    const double ds = per_joint ? s.joint_limit_safety(j) : s.limit_safety;
    if (std::isfinite(lo(j)) && q(j) - lo(j) < di)
      speed_lo = std::max(speed_lo, DampedSpeed(q(j) - lo(j), di, ds, s.limit_damping));
    if (std::isfinite(hi(j)) && hi(j) - q(j) < di)
      speed_hi = std::min(speed_hi, -DampedSpeed(hi(j) - q(j), di, ds, s.limit_damping));
    double a_lo = (speed_lo - qd(j)) / s.dt, a_hi = (speed_hi - qd(j)) / s.dt;
    if (a_lo > a_hi) a_lo = a_hi = 0.5 * (a_lo + a_hi);  // Both limits bind: stay feasible.
    qp.x_lower(off + j) = a_lo;
    qp.x_upper(off + j) = a_hi;
  }
  if (nl > 0) qp.x_lower.tail(nl).setZero();
  return out;
}

Eigen::VectorXd WholeBodyQp::JointAccelerations(const RobotModel& model, const WbcProblem& /*p*/,
                                                const Eigen::VectorXd& x) {
  return x.segment(model.joint_velocity_offset(), model.num_joints());
}

}  // namespace ukemi::wbc
