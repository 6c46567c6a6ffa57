#include "controller/wbc/whole_body_qp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "controller/geometry/segment.h"
#include "engine/model/robot_model.h"

namespace ukemi::wbc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The damped bound on the speed toward a limit at distance d (≤ 0: no bound needed yet).
double DampedSpeed(double d, double interaction, double safety, double damping) {
  return -damping * (d - safety) / (interaction - safety);
}

/// The deceleration a joint can count on to brake [rad/s²]: half of the torque its limit leaves
/// beside the bias (gravity, Coriolis), on its own inertia H_jj (armature included). The other
/// half is left to the tasks and to the coupling with the other joints. None (∞) for a joint
/// without an effort limit.
double BrakingAcceleration(double effort, double bias, double inertia) {
  constexpr double kShare = 0.5, kLeast = 1.0;  // [-], [rad/s²]
  if (!std::isfinite(effort) || inertia <= 0) return kInf;
  return std::max(kLeast, kShare * (effort - std::abs(bias)) / inertia);
}

/// The speed toward a limit at distance d from which braking at `brake` still stops the joint
/// `stop_at` before the limit, after this period's motion at `speed` (> 0: toward it):
/// √(2 ā (d − d_stop − ΔT v⁺)), the viability bound of one joint (Del Prete, RA-L 2018).
double BrakingSpeed(double d, double speed, double dt, double stop_at, double brake) {
  if (!std::isfinite(brake) || !std::isfinite(d)) return kInf;
  return std::sqrt(2 * brake * std::max(0.0, d - stop_at - dt * std::max(0.0, speed)));
}

}  // namespace

double CapsuleDistance(const RobotModel& model, const Capsule& a, const Capsule& b,
                       Eigen::Vector3d* p_a, Eigen::Vector3d* p_b) {
  const FrameId fa = a.frame_id.Resolve(model, a.frame), fb = b.frame_id.Resolve(model, b.frame);
  const Eigen::Vector3d a0 = model.CalcPointPosition(fa, a.a),
                        a1 = model.CalcPointPosition(fa, a.b);
  const Eigen::Vector3d b0 = model.CalcPointPosition(fb, b.a),
                        b1 = model.CalcPointPosition(fb, b.b);
  double s = 0, t = 0;
  geometry::ClosestOnSegments(a0, a1, b0, b1, s, t);
  const Eigen::Vector3d ca = a0 + s * (a1 - a0), cb = b0 + t * (b1 - b0);
  if (p_a) *p_a = ca;
  if (p_b) *p_b = cb;
  return (ca - cb).norm() - a.radius - b.radius;
}

Eigen::Vector3d PointInFrame(const RobotModel& model, FrameId frame, const Eigen::Vector3d& p_W) {
  return model.CalcFrameRotation(frame).transpose() *
         (p_W - model.CalcPointPosition(frame, Eigen::Vector3d::Zero()));
}

Eigen::Vector3d PointInFrame(const RobotModel& model, const std::string& frame,
                             const Eigen::Vector3d& p_W) {
  return PointInFrame(model, model.RequireFrame(frame), p_W);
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
  WbcProblem out;
  Build(model, tasks, contacts, collisions, out);
  return out;
}

void WholeBodyQp::Build(const RobotModel& model, const std::vector<const tasks::Task*>& tasks,
                        const std::vector<SupportContact>& contacts,
                        const std::vector<CollisionPair>& collisions, WbcProblem& out) const {
  const WbcSettings& s = settings_;
  const int nv = model.nv(), nj = model.num_joints(), off = model.joint_velocity_offset();
  const Eigen::VectorXd& v = model.generalized_velocity();
  out.nv = nv;
  out.generator_points.clear();
  out.generator_dirs.clear();

  // Friction-cone generators of every contact point: n ± μ t_i, normalized.
  size_t num_points = 0;
  for (const SupportContact& sc : contacts) num_points += sc.points_W.size();
  if (point_J_.size() < num_points) point_J_.resize(num_points);  // Per contact point, 3 × nv.
  point_Jdv_.resize(num_points);
  size_t point = 0;
  for (const SupportContact& sc : contacts) {
    const FrameId f = sc.frame_id.Resolve(model, sc.frame);
    Eigen::Vector3d t1, t2;
    SurfaceTangents(sc.normal_W, t1, t2);
    for (const Eigen::Vector3d& p : sc.points_W) {
      const Eigen::Vector3d p_F = PointInFrame(model, f, p);
      point_J_[point].resize(3, nv);
      model.CalcPointJacobian(f, p_F, point_J_[point]);
      point_Jdv_[point] = model.CalcPointJdotV(f, p_F);
      ++point;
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
    const int pk = k / s.generators;
    JtG.col(k).noalias() =
        point_J_[static_cast<size_t>(pk)].transpose() * out.generator_dirs[static_cast<size_t>(k)];
  }

  qp::QpProblem& qp = out.qp;
  qp.H.setZero(n, n);
  qp.g.setZero(n);
  // Σ_k w_k E_k, E_k = ½‖S(J q̈ − a*)‖² with a* = k_p ϑ − k_v J q̇ − J̇q̇ (Eq. 3.1).
  // The tasks' terms into kept storage, one slot per task (no allocation once warm).
  if (terms_.size() < tasks.size()) terms_.resize(tasks.size());
  for (size_t k = 0; k < tasks.size(); ++k) {
    const tasks::Task* task = tasks[k];
    if (task->weight <= 0) continue;
    TaskScratch& sc = terms_[k];
    task->Evaluate(model, sc.terms);
    const tasks::TaskTerms& t = sc.terms;
    task->DesiredAcceleration(t, v, sc.a);
    sc.w.setConstant(t.error.size(), task->weight);
    if (task->dim_weight.size() == t.error.size()) sc.w = sc.w.cwiseProduct(task->dim_weight);
    sc.WJ.noalias() = sc.w.asDiagonal() * t.J;
    qp.H.topLeftCorner(nv, nv).noalias() += t.J.transpose() * sc.WJ;
    qp.g.head(nv).noalias() -= sc.WJ.transpose() * sc.a;
  }
  qp.H.topLeftCorner(nv, nv).diagonal().array() += s.regularization;
  if (nl > 0) qp.H.bottomRightCorner(nl, nl).diagonal().array() += s.lambda_weight;  // w_λ‖λ‖²

  model.CalcMassMatrix(out.mass);
  model.CalcBias(out.bias);
  const Eigen::MatrixXd& M = out.mass;
  const Eigen::VectorXd& c = out.bias;
  // The rows, counted first so that the kept matrices are sized once.
  const Eigen::VectorXd& effort = model.joint_effort();
  int num_eq = off, num_in = 0;
  if (s.torque_limits)
    for (int j = 0; j < nj; ++j) num_in += std::isfinite(effort(j)) ? 1 : 0;
  num_eq += 2 * static_cast<int>(contacts.size());
  num_in += static_cast<int>(num_points);
  num_in += static_cast<int>(collisions.size());  // At most; the unused rows are dropped below.
  qp.A_eq.resize(num_eq, n);
  qp.b_eq.resize(num_eq);
  qp.C.resize(num_in, n);
  qp.c_lower.resize(num_in);
  qp.c_upper.resize(num_in);
  int eq = 0, in = 0;
  // Eq. 1.1 / 3.9, unactuated (floating-base) rows: H_b q̈ + c_b = (JᵀGλ)_b.
  for (int r = 0; r < off; ++r, ++eq) {
    qp.A_eq.row(eq) << M.row(r), -JtG.row(r);
    qp.b_eq(eq) = -c(r);
  }
  // Joint rows: the torque τ = H_j q̈ + c_j − (JᵀGλ)_j within its limits.
  if (s.torque_limits) {
    for (int j = 0; j < nj; ++j) {
      if (!std::isfinite(effort(j))) continue;
      qp.C.row(in) << M.row(off + j), -JtG.row(off + j);
      qp.c_lower(in) = -effort(j) - c(off + j);
      qp.c_upper(in) = effort(j) - c(off + j);
      ++in;
    }
  }
  out.num_torque_rows = in;
  // Eq. 3.22: supporting contacts do not slide (tangential velocity → 0 within ΔT, at the
  // centroid of the body's points) and do not sink (normal velocity of each point ≥ 0 after ΔT).
  {
    size_t pt = 0;
    Jc_.resize(3, nv);
    for (const SupportContact& sc : contacts) {
      const FrameId f = sc.frame_id.Resolve(model, sc.frame);
      Eigen::Vector3d t1, t2;
      SurfaceTangents(sc.normal_W, t1, t2);
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const auto& p : sc.points_W) centroid += p;
      centroid /= static_cast<double>(std::max<size_t>(1, sc.points_W.size()));
      const Eigen::Vector3d c_F = PointInFrame(model, f, centroid);
      model.CalcPointJacobian(f, c_F, Jc_);
      const Eigen::Vector3d jdv = model.CalcPointJdotV(f, c_F), vc = Jc_ * v;
      for (const Eigen::Vector3d& t : {t1, t2}) {
        qp.A_eq.row(eq).setZero();
        qp.A_eq.row(eq).head(nv).noalias() = t.transpose() * Jc_;
        qp.b_eq(eq) = -t.dot(vc) / s.dt - t.dot(jdv);
        ++eq;
      }
      for (size_t k = 0; k < sc.points_W.size(); ++k, ++pt) {
        const Eigen::MatrixXd& Jp = point_J_[pt];
        qp.C.row(in).setZero();
        qp.C.row(in).head(nv).noalias() = sc.normal_W.transpose() * Jp;
        const Eigen::Vector3d vp = Jp * v;
        qp.c_lower(in) = -sc.normal_W.dot(vp) / s.dt - sc.normal_W.dot(point_Jdv_[pt]);
        qp.c_upper(in) = kInf;
        ++in;
      }
    }
  }
  // Self-collision avoidance: d ≥ d_s through ḋ ≥ −ξ (d − d_s)/(d_i − d_s) once d < d_i.
  Jc_.resize(3, nv);
  Jd_.resize(3, nv);
  for (const CollisionPair& pair : collisions) {
    Eigen::Vector3d pa, pb;
    const double d = CapsuleDistance(model, pair.first, pair.second, &pa, &pb);
    if (d >= s.collision_interaction) continue;
    const Eigen::Vector3d diff = pa - pb;
    if (diff.norm() < 1e-9) continue;  // Axes crossing: no direction to push along.
    const Eigen::Vector3d nrm = diff.normalized();
    const FrameId fa = pair.first.frame_id.Resolve(model, pair.first.frame);
    const FrameId fb = pair.second.frame_id.Resolve(model, pair.second.frame);
    const Eigen::Vector3d pa_F = PointInFrame(model, fa, pa), pb_F = PointInFrame(model, fb, pb);
    model.CalcPointJacobian(fa, pa_F, Jc_);
    model.CalcPointJacobian(fb, pb_F, Jd_);
    Jc_ -= Jd_;  // J = J_a − J_b
    const double jdv = nrm.dot(model.CalcPointJdotV(fa, pa_F) - model.CalcPointJdotV(fb, pb_F));
    const Eigen::Vector3d Jv = Jc_ * v;
    const double ddot = nrm.dot(Jv);
    // Closer than the safety distance the pair may not get closer (ḋ ≥ 0); it is not asked to
    // separate within one period. Bodies pressed together by a contact (an arm between the
    // torso and the ground, side_fall at rest) cannot, and asking made the QP infeasible with
    // the torque limits at every tick (193 of side_fall's 284 solves under stiff).
    const double ddot_min = std::min(
        0.0, DampedSpeed(d, s.collision_interaction, s.collision_safety, s.collision_damping));
    qp.C.row(in).setZero();
    qp.C.row(in).head(nv).noalias() = nrm.transpose() * Jc_;
    qp.c_lower(in) = (ddot_min - ddot) / s.dt - jdv;
    qp.c_upper(in) = kInf;
    ++in;
  }
  // Drop the collision rows not used (resizing down keeps the rows above: conservativeResize).
  if (in < num_in) {
    qp.C.conservativeResize(in, n);
    qp.c_lower.conservativeResize(in);
    qp.c_upper.conservativeResize(in);
  }
  out.num_equalities = eq;
  out.num_inequalities = in;

  // Bounds: joint velocity limits and damped joint position limits on q̈; λ ≥ 0.
  qp.x_lower.setConstant(n, -kInf);
  qp.x_upper.setConstant(n, kInf);
  const Eigen::VectorXd &q = model.joint_q(), &qd = model.joint_qd();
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
    const double brake =
        s.braking ? BrakingAcceleration(effort(j), c(off + j), M(off + j, off + j)) : kInf;
    if (s.braking) {
      // Outside the band too: never faster toward a limit than braking at ā stops at the band.
      speed_lo = std::max(speed_lo, -BrakingSpeed(q(j) - lo(j), -qd(j), s.dt, di, brake));
      speed_hi = std::min(speed_hi, BrakingSpeed(hi(j) - q(j), qd(j), s.dt, di, brake));
    }
    double a_lo = (speed_lo - qd(j)) / s.dt, a_hi = (speed_hi - qd(j)) / s.dt;
    if (s.braking) {
      // A joint already too fast (an impact, a push) is asked to brake with its whole torque
      // headroom 2ā, not more: more contradicts its torque row and the QP has no point.
      a_lo = std::min(a_lo, 2 * brake);
      a_hi = std::max(a_hi, -2 * brake);
    }
    if (a_lo > a_hi) a_lo = a_hi = 0.5 * (a_lo + a_hi);  // Both limits bind: stay feasible.
    qp.x_lower(off + j) = a_lo;
    qp.x_upper(off + j) = a_hi;
  }
  if (nl > 0) qp.x_lower.tail(nl).setZero();
}

Eigen::VectorXd WholeBodyQp::JointAccelerations(const RobotModel& model, const WbcProblem& /*p*/,
                                                const Eigen::VectorXd& x) {
  return x.segment(model.joint_velocity_offset(), model.num_joints());
}

}  // namespace ukemi::wbc
