#include <limits>
#include <stdexcept>

#include "engine/model/simbody_robot_model_internal.h"

namespace ukemi {
namespace {

Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Vec3 ToSimTK(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
SimTK::Mat33 ToSimTK(const Eigen::Matrix3d& m) {
  return SimTK::Mat33(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1),
                      m(2, 2));
}
Eigen::Matrix3d Skew(const SimTK::Vec3& a) {
  Eigen::Matrix3d S;
  S << 0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0;
  return S;
}

}  // namespace

SimbodyRobotModel::SimbodyRobotModel(const SimTK::SimbodyMatterSubsystem& matter,
                                     const RobotDescription& robot,
                                     std::vector<SimTK::MobilizedBodyIndex> mobods, double gravity,
                                     double effort_scale, Eigen::VectorXd armature)
    : matter_(matter), gravity_(gravity), fixed_base_(robot.fixed_base) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lo, hi, ef, ve;
  nv_ = fixed_base_ ? 0 : 6;
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    const BodyDescription& bd = robot.bodies[b];
    const JointDescription& j = bd.joint;
    Body body;
    body.mobod = mobods[b];
    body.parent = bd.parent;
    body.mass = bd.mass;
    body.com_B = ToSimTK(bd.com);
    body.inertia_com_B = ToSimTK(bd.inertia);
    body.axis_B = ToSimTK(j.axis.normalized());
    total_mass_ += bd.mass;
    if (j.type == JointType::kFree) {
      body.dofs = Dofs::kFree;
      body.u = 0;
    } else if (j.type != JointType::kWeld) {
      body.dofs = j.type == JointType::kPrismatic ? Dofs::kPrismatic : Dofs::kRevolute;
      body.u = nv_++;
      body.joint = static_cast<int>(joint_names_.size());
      joint_body_.push_back(static_cast<int>(b));
      joint_names_.push_back(j.name);
      lo.push_back(j.has_limits ? j.lower : -inf);
      hi.push_back(j.has_limits ? j.upper : inf);
      ef.push_back(j.effort > 0 ? j.effort * effort_scale : inf);
      ve.push_back(j.velocity > 0 ? j.velocity : inf);
    }
    bodies_.push_back(body);
  }
  auto vec = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
  };
  lower_ = vec(lo);
  upper_ = vec(hi);
  effort_ = vec(ef);
  velocity_ = vec(ve);
  armature_ =
      armature.size() == num_joints() ? std::move(armature) : Eigen::VectorXd::Zero(num_joints());
  for (const auto& f : robot.frames) {
    const FrameRef ref{f.body,
                       SimTK::Transform(SimTK::Rotation(ToSimTK(f.X_BF.R)), ToSimTK(f.X_BF.p))};
    const auto [it, added] = frame_index_.try_emplace(f.name, static_cast<int>(frames_.size()));
    if (added)
      frames_.push_back(ref);
    else
      frames_[static_cast<size_t>(it->second)] = ref;  // A later frame of the same name wins.
  }
  v_.resize(nv_);
  q_.resize(num_joints());
  qd_.resize(num_joints());
  composite_.resize(bodies_.size());
  motion_.resize(static_cast<size_t>(nv_));
  wrench_.resize(bodies_.size());
  subtree_mass_.resize(bodies_.size());
  subtree_moment_.resize(bodies_.size());
}

void SimbodyRobotModel::set_state(const SimTK::State* state) {
  // The speeds' layout is the documented one (robot_model.h) only if Simbody numbered the
  // mobilizers' speeds in body order; checked here once per state, cheaply.
  if (state_ == nullptr && state != nullptr) {
    if (state->getNU() != nv_)
      throw std::logic_error("SimbodyRobotModel: the system has bodies that are not the robot's");
    for (const Body& b : bodies_)
      if (b.u >= 0 && matter_.getMobilizedBody(b.mobod).getFirstUIndex(*state) != b.u)
        throw std::logic_error("SimbodyRobotModel: speeds not in body order");
  }
  state_ = state;
}

FrameId SimbodyRobotModel::FindFrame(const std::string& frame) const {
  const auto it = frame_index_.find(frame);
  return it == frame_index_.end() ? FrameId{} : FrameId{it->second};
}

const Eigen::VectorXd& SimbodyRobotModel::generalized_velocity() const {
  const SimTK::Vector& u = state_->getU();
  for (int i = 0; i < nv_; ++i) v_(i) = u[i];
  return v_;
}

const Eigen::VectorXd& SimbodyRobotModel::joint_q() const {
  for (int j = 0; j < num_joints(); ++j)
    q_(j) = Mobod(joint_body_[static_cast<size_t>(j)]).getOneQ(*state_, SimTK::MobilizerQIndex(0));
  return q_;
}

const Eigen::VectorXd& SimbodyRobotModel::joint_qd() const {
  for (int j = 0; j < num_joints(); ++j)
    qd_(j) = Mobod(joint_body_[static_cast<size_t>(j)]).getOneU(*state_, SimTK::MobilizerUIndex(0));
  return qd_;
}

SimbodyRobotModel::Spatial SimbodyRobotModel::MotionColumn(int b, int k,
                                                           const SimTK::Vec3& P) const {
  const Body& body = bodies_[static_cast<size_t>(b)];
  const SimTK::Transform& X_WB = Mobod(b).getBodyTransform(*state_);
  SimTK::Vec3 w(0), v(0);  // The spatial velocity at P of unit speed k: v_P = v_o + ω × (P − o).
  switch (body.dofs) {
    case Dofs::kFree:
      if (k < 3) {
        w[k] = 1;
        v = w % (P - X_WB.p());
      } else {
        v[k - 3] = 1;
      }
      break;
    case Dofs::kRevolute:
      w = X_WB.R() * body.axis_B;
      v = w % (P - X_WB.p());
      break;
    case Dofs::kPrismatic:
      v = X_WB.R() * body.axis_B;
      break;
    case Dofs::kNone:
      break;
  }
  Spatial s;
  s << w[0], w[1], w[2], v[0], v[1], v[2];
  return s;
}

void SimbodyRobotModel::CalcMassMatrix(Eigen::MatrixXd& H) const {
  // Composite-rigid-body algorithm: H_ij = s_iᵀ I^c s_j with I^c the spatial inertia of the
  // subtree of the deeper of the two speeds' bodies (Featherstone 2008, §6.2), every quantity
  // about the base origin P in world axes; plus the armature on the joints' diagonal (Eq. 1.1
  // with the rotor inertia of docs/engine.md).
  if (H.rows() != nv_ || H.cols() != nv_) H.resize(nv_, nv_);
  H.setZero();
  const SimTK::Vec3 P = Mobod(0).getBodyTransform(*state_).p();
  const auto n = bodies_.size();
  for (size_t b = 0; b < n; ++b) {
    const Body& body = bodies_[b];
    const SimTK::Transform& X_WB = Mobod(static_cast<int>(b)).getBodyTransform(*state_);
    const SimTK::Vec3 c = X_WB * body.com_B - P;
    const SimTK::Mat33 I_W = X_WB.R() * body.inertia_com_B * ~X_WB.R();
    Eigen::Matrix3d I;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) I(r, k) = I_W(r, k);
    const Eigen::Vector3d ce = ToEigen(c);
    const Eigen::Matrix3d C = Skew(c);
    Inertia6& M = composite_[b];
    M.topLeftCorner<3, 3>() =
        I + body.mass * (ce.squaredNorm() * Eigen::Matrix3d::Identity() - ce * ce.transpose());
    M.topRightCorner<3, 3>() = body.mass * C;
    M.bottomLeftCorner<3, 3>() = -body.mass * C;
    M.bottomRightCorner<3, 3>() = body.mass * Eigen::Matrix3d::Identity();
  }
  for (size_t b = n; b-- > 1;)
    if (bodies_[b].parent >= 0) composite_[static_cast<size_t>(bodies_[b].parent)] += composite_[b];
  // Each speed's motion subspace once (the pairs below reuse an ancestor's for every descendant).
  for (size_t b = 0; b < n; ++b) {
    const Body& body = bodies_[b];
    if (body.u < 0) continue;
    const int nd = body.dofs == Dofs::kFree ? 6 : 1;
    for (int k = 0; k < nd; ++k)
      motion_[static_cast<size_t>(body.u + k)] = MotionColumn(static_cast<int>(b), k, P);
  }
  for (size_t b = 0; b < n; ++b) {
    const Body& body = bodies_[b];
    if (body.u < 0) continue;
    const int nd = body.dofs == Dofs::kFree ? 6 : 1;
    for (int k = 0; k < nd; ++k) {
      const int bi = static_cast<int>(b);
      const int i = body.u + k;
      const Spatial F = composite_[b] * motion_[static_cast<size_t>(i)];
      for (int a = bi; a >= 0; a = bodies_[static_cast<size_t>(a)].parent) {
        const Body& anc = bodies_[static_cast<size_t>(a)];
        if (anc.u < 0) continue;
        const int na = anc.dofs == Dofs::kFree ? 6 : 1;
        for (int l = 0; l < na && (a != bi || l <= k); ++l) {
          const int j = anc.u + l;
          H(i, j) = H(j, i) = motion_[static_cast<size_t>(j)].dot(F);
        }
      }
    }
    if (body.joint >= 0) H(body.u, body.u) += armature_(body.joint);
  }
}

void SimbodyRobotModel::CalcBias(Eigen::VectorXd& c) const {
  // c = C(q, v) − g(q) (Eq. 1.1): inverse dynamics at v̇ = 0. Each body needs the wrench of its
  // velocity-dependent inertial forces less its weight; the wrenches add up from the leaves to
  // the root, each shifted to its parent's origin, and each speed takes its axis's share.
  if (c.size() != nv_) c.resize(nv_);
  const auto n = bodies_.size();
  for (size_t b = 0; b < n; ++b) {
    const Body& body = bodies_[b];
    const SimTK::Rotation& R_WB = Mobod(static_cast<int>(b)).getBodyRotation(*state_);
    const SimTK::Vec3 f(0, 0, -body.mass * gravity_);
    const SimTK::SpatialVec& inertial = matter_.getTotalCentrifugalForces(*state_, body.mobod);
    wrench_[b] = SimTK::SpatialVec(inertial[0] - (R_WB * body.com_B) % f, inertial[1] - f);
  }
  for (size_t b = n; b-- > 1;) {
    const int p = bodies_[b].parent;
    if (p < 0) continue;
    const SimTK::Vec3 r = Mobod(static_cast<int>(b)).getBodyTransform(*state_).p() -
                          Mobod(p).getBodyTransform(*state_).p();
    SimTK::SpatialVec& W = wrench_[static_cast<size_t>(p)];
    W[0] += wrench_[b][0] + r % wrench_[b][1];
    W[1] += wrench_[b][1];
  }
  for (size_t b = 0; b < n; ++b) {
    const Body& body = bodies_[b];
    const SimTK::SpatialVec& W = wrench_[b];
    const SimTK::Vec3 a = Mobod(static_cast<int>(b)).getBodyRotation(*state_) * body.axis_B;
    switch (body.dofs) {
      case Dofs::kFree:
        for (int k = 0; k < 3; ++k) {
          c(body.u + k) = W[0][k];
          c(body.u + 3 + k) = W[1][k];
        }
        break;
      case Dofs::kRevolute:
        c(body.u) = ~a * W[0];
        break;
      case Dofs::kPrismatic:
        c(body.u) = ~a * W[1];
        break;
      case Dofs::kNone:
        break;
    }
  }
}

Eigen::Vector3d SimbodyRobotModel::CalcPointPosition(FrameId frame,
                                                     const Eigen::Vector3d& p_F) const {
  const FrameRef& f = Frame(frame);
  return ToEigen(Mobod(f.body).getBodyTransform(*state_) * (f.X_BF * ToSimTK(p_F)));
}

void SimbodyRobotModel::CalcPointJacobian(FrameId frame, const Eigen::Vector3d& p_F,
                                          Eigen::Ref<Eigen::MatrixXd> J) const {
  // Column of each speed between the point's body and the root: a × (p − o) for a revolute
  // joint of world axis a through o, a for a prismatic one, (−[p − o]×, 1) for a free base.
  const FrameRef& f = Frame(frame);
  const SimTK::Vec3 p = Mobod(f.body).getBodyTransform(*state_) * (f.X_BF * ToSimTK(p_F));
  J.setZero();
  for (int k = f.body; k >= 0; k = bodies_[static_cast<size_t>(k)].parent) {
    const Body& body = bodies_[static_cast<size_t>(k)];
    if (body.u < 0) continue;
    const SimTK::Transform& X_WB = Mobod(k).getBodyTransform(*state_);
    const SimTK::Vec3 a = X_WB.R() * body.axis_B;
    if (body.dofs == Dofs::kFree) {
      J.middleCols<3>(body.u) = -Skew(p - X_WB.p());
      J.middleCols<3>(body.u + 3).setIdentity();
    } else {
      J.col(body.u) = ToEigen(body.dofs == Dofs::kPrismatic ? a : a % (p - X_WB.p()));
    }
  }
}

SimTK::Vec3 SimbodyRobotModel::BodyPointJdotV(int b, const SimTK::Vec3& r_W) const {
  // The body's acceleration at v̇ = 0 (its total Coriolis acceleration, which the State caches
  // at Stage::Velocity) shifted to the point: what calcBiasForStationJacobian returns.
  const SimTK::SpatialVec& A =
      matter_.getTotalCoriolisAcceleration(*state_, bodies_[static_cast<size_t>(b)].mobod);
  const SimTK::Vec3& w = Mobod(b).getBodyAngularVelocity(*state_);
  return A[1] + A[0] % r_W + w % (w % r_W);
}

Eigen::Vector3d SimbodyRobotModel::CalcPointJdotV(FrameId frame, const Eigen::Vector3d& p_F) const {
  const FrameRef& f = Frame(frame);
  const SimTK::Vec3 r = Mobod(f.body).getBodyRotation(*state_) * (f.X_BF * ToSimTK(p_F));
  return ToEigen(BodyPointJdotV(f.body, r));
}

Eigen::Matrix3d SimbodyRobotModel::CalcFrameRotation(FrameId frame) const {
  const FrameRef& f = Frame(frame);
  const SimTK::Rotation R = Mobod(f.body).getBodyRotation(*state_) * f.X_BF.R();
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = R.asMat33()(i, j);
  return out;
}

Eigen::Vector3d SimbodyRobotModel::Com() const {
  return ToEigen(matter_.calcSystemMassCenterLocationInGround(*state_));
}

void SimbodyRobotModel::CalcComJacobian(Eigen::Ref<Eigen::MatrixXd> J) const {
  // A speed moves the subtree beyond it rigidly: its column is (m_sub / M) times the point
  // Jacobian column at the subtree's mass centre, a × (Σ m c − m_sub o) / M for a revolute joint.
  const auto n = bodies_.size();
  for (size_t b = 0; b < n; ++b) {
    const Body& body = bodies_[b];
    subtree_mass_[b] = body.mass;
    subtree_moment_[b] =
        body.mass * (Mobod(static_cast<int>(b)).getBodyTransform(*state_) * body.com_B);
  }
  for (size_t b = n; b-- > 1;) {
    const int p = bodies_[b].parent;
    if (p < 0) continue;
    subtree_mass_[static_cast<size_t>(p)] += subtree_mass_[b];
    subtree_moment_[static_cast<size_t>(p)] += subtree_moment_[b];
  }
  J.setZero();
  for (size_t b = 0; b < n; ++b) {
    const Body& body = bodies_[b];
    if (body.u < 0) continue;
    const SimTK::Transform& X_WB = Mobod(static_cast<int>(b)).getBodyTransform(*state_);
    const SimTK::Vec3 a = X_WB.R() * body.axis_B;
    const SimTK::Vec3 m_r = subtree_moment_[b] - subtree_mass_[b] * X_WB.p();  // m_sub (c − o)
    switch (body.dofs) {
      case Dofs::kFree:
        J.middleCols<3>(body.u) = -Skew(m_r / total_mass_);
        J.middleCols<3>(body.u + 3) =
            (subtree_mass_[b] / total_mass_) * Eigen::Matrix3d::Identity();
        break;
      case Dofs::kRevolute:
        J.col(body.u) = ToEigen(a % m_r / total_mass_);
        break;
      case Dofs::kPrismatic:
        J.col(body.u) = ToEigen(a * (subtree_mass_[b] / total_mass_));
        break;
      case Dofs::kNone:
        break;
    }
  }
}

Eigen::Vector3d SimbodyRobotModel::ComJdotV() const {
  // J̇v_com = Σ m_b (J̇v)_b(com_b) / M.
  SimTK::Vec3 acc(0);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = bodies_[b];
    const int bi = static_cast<int>(b);
    acc += body.mass * BodyPointJdotV(bi, Mobod(bi).getBodyRotation(*state_) * body.com_B);
  }
  return ToEigen(acc / total_mass_);
}

Eigen::Vector3d SimbodyRobotModel::RelativePointPositionAt(const Eigen::VectorXd& joint_q,
                                                           const std::string& frame,
                                                           const Eigen::Vector3d& p_F,
                                                           const std::string& reference) const {
  if (joint_q.size() != num_joints())
    throw std::invalid_argument("RobotModel: RelativePointPositionAt needs one q per joint");
  const FrameRef& f = Frame(frame);
  const FrameRef& r = Frame(reference);
  if (scratch_.getNQ() != state_->getNQ()) scratch_ = *state_;
  for (int j = 0; j < num_joints(); ++j)
    Mobod(joint_body_[static_cast<size_t>(j)])
        .setOneQ(scratch_, SimTK::MobilizerQIndex(0), joint_q(j));
  matter_.getSystem().realize(scratch_, SimTK::Stage::Position);
  const SimTK::Transform X_WF = Mobod(f.body).getBodyTransform(scratch_) * f.X_BF;
  const SimTK::Transform X_WR = Mobod(r.body).getBodyTransform(scratch_) * r.X_BF;
  return ToEigen(~X_WR * (X_WF * ToSimTK(p_F)));
}

}  // namespace ukemi
