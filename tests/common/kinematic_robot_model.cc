#include "tests/common/kinematic_robot_model.h"

#include <Eigen/Geometry>
#include <limits>
#include <stdexcept>

namespace ukemi::test {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

bool Movable(JointType t) { return t != JointType::kFree && t != JointType::kWeld; }

}  // namespace

KinematicRobotModel::KinematicRobotModel(RobotDescription robot, double gravity,
                                         double effort_scale, bool armature)
    : robot_(std::move(robot)), gravity_(gravity), armature_(armature) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lo, hi, ef, ve;
  offset_ = robot_.bodies.front().joint.type == JointType::kFree ? 6 : 0;
  for (const BodyDescription& b : robot_.bodies) {
    total_mass_ += b.mass;
    if (!Movable(b.joint.type)) {
      joint_of_body_.push_back(-1);
      continue;
    }
    joint_of_body_.push_back(static_cast<int>(joint_names_.size()));
    joint_names_.push_back(b.joint.name);
    lo.push_back(b.joint.has_limits ? b.joint.lower : -inf);
    hi.push_back(b.joint.has_limits ? b.joint.upper : inf);
    ef.push_back(b.joint.effort > 0 ? b.joint.effort * effort_scale : inf);
    ve.push_back(b.joint.velocity > 0 ? b.joint.velocity : inf);
  }
  const auto vec = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
  };
  lower_ = vec(lo);
  upper_ = vec(hi);
  effort_ = vec(ef);
  velocity_ = vec(ve);
  nv_ = offset_ + num_joints();
  for (const NamedFrame& f : robot_.frames) {
    const auto [it, added] = frame_index_.try_emplace(f.name, static_cast<int>(frames_.size()));
    if (added)
      frames_.push_back(f);
    else
      frames_[static_cast<size_t>(it->second)] = f;  // A later frame of the same name wins.
  }
  SetState(Pose{}, Eigen::VectorXd::Zero(num_joints()), Eigen::VectorXd::Zero(nv_));
}

void KinematicRobotModel::Kinematics(const Pose& X_WBase, const Eigen::VectorXd& q,
                                     std::vector<Pose>& X_W) const {
  X_W.resize(robot_.bodies.size());
  for (size_t b = 0; b < robot_.bodies.size(); ++b) {
    const BodyDescription& body = robot_.bodies[b];
    const JointDescription& j = body.joint;
    if (j.type == JointType::kFree) {
      X_W[b] = X_WBase;
      continue;
    }
    const Pose X_WP = body.parent < 0 ? Pose{} : X_W[static_cast<size_t>(body.parent)];
    Pose X_JB;  // The joint's motion: about (revolute) or along (prismatic) its axis.
    const int k = joint_of_body_[b];
    if (j.type == JointType::kRevolute || j.type == JointType::kContinuous)
      X_JB.R = Eigen::AngleAxisd(q(k), j.axis).toRotationMatrix();
    else if (j.type == JointType::kPrismatic)
      X_JB.p = j.axis * q(k);
    X_W[b] = X_WP * j.X_PJ * X_JB;
  }
}

void KinematicRobotModel::SetState(const Pose& X_WBase, const Eigen::VectorXd& joint_q,
                                   const Eigen::VectorXd& v) {
  if (joint_q.size() != num_joints() || v.size() != nv_)
    throw std::invalid_argument("KinematicRobotModel: state of the wrong size");
  q_ = joint_q;
  v_ = v;
  qd_ = v.tail(num_joints());
  Kinematics(X_WBase, q_, X_W_);
  // Velocities and the accelerations at v̇ = 0, from the root out (each body's origin is its
  // joint's, a prismatic joint's moved along the axis).
  const size_t n = robot_.bodies.size();
  w_.assign(n, Eigen::Vector3d::Zero());
  v_origin_.assign(n, Eigen::Vector3d::Zero());
  alpha_.assign(n, Eigen::Vector3d::Zero());
  a_origin_.assign(n, Eigen::Vector3d::Zero());
  for (size_t b = 0; b < n; ++b) {
    const BodyDescription& body = robot_.bodies[b];
    const JointDescription& j = body.joint;
    if (j.type == JointType::kFree) {
      w_[b] = v_.head<3>();
      v_origin_[b] = v_.segment<3>(3);
      continue;
    }
    Eigen::Vector3d w_p = Eigen::Vector3d::Zero(), v_p = w_p, alpha_p = w_p, a_p = w_p, o_p = w_p;
    if (body.parent >= 0) {
      const auto p = static_cast<size_t>(body.parent);
      w_p = w_[p];
      v_p = v_origin_[p];
      alpha_p = alpha_[p];
      a_p = a_origin_[p];
      o_p = X_W_[p].p;
    }
    const Eigen::Vector3d r = X_W_[b].p - o_p;
    w_[b] = w_p;
    v_origin_[b] = v_p + w_p.cross(r);
    alpha_[b] = alpha_p;
    a_origin_[b] = a_p + alpha_p.cross(r) + w_p.cross(w_p.cross(r));
    const int k = joint_of_body_[b];
    if (k < 0) continue;
    const Eigen::Vector3d axis_qd = X_W_[b].R * j.axis * v_(offset_ + k);
    if (j.type == JointType::kPrismatic) {
      v_origin_[b] += axis_qd;
      a_origin_[b] += 2 * w_p.cross(axis_qd);
    } else {
      w_[b] += axis_qd;
      alpha_[b] += w_p.cross(axis_qd);
    }
  }
}

const NamedFrame& KinematicRobotModel::Frame(FrameId f) const {
  if (!f.valid() || static_cast<size_t>(f.index) >= frames_.size())
    throw std::invalid_argument("KinematicRobotModel: invalid FrameId");
  return frames_[static_cast<size_t>(f.index)];
}

FrameId KinematicRobotModel::FindFrame(const std::string& frame) const {
  const auto it = frame_index_.find(frame);
  return it == frame_index_.end() ? FrameId{} : FrameId{it->second};
}

void KinematicRobotModel::BodyPointJacobian(int b, const Eigen::Vector3d& p_W,
                                            Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  for (int k = b; k >= 0; k = robot_.bodies[static_cast<size_t>(k)].parent) {
    const auto kb = static_cast<size_t>(k);
    const JointDescription& j = robot_.bodies[kb].joint;
    if (j.type == JointType::kFree) {
      J.leftCols<3>() = -Skew(p_W - X_W_[kb].p);  // ω × (p − o) = −[p − o]× ω.
      J.middleCols<3>(3).setIdentity();
      continue;
    }
    const int i = joint_of_body_[kb];
    if (i < 0) continue;
    const Eigen::Vector3d a = X_W_[kb].R * j.axis;
    J.col(offset_ + i) = j.type == JointType::kPrismatic ? a : a.cross(p_W - X_W_[kb].p);
  }
}

void KinematicRobotModel::BodyAngularJacobian(int b, Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  for (int k = b; k >= 0; k = robot_.bodies[static_cast<size_t>(k)].parent) {
    const auto kb = static_cast<size_t>(k);
    const JointDescription& j = robot_.bodies[kb].joint;
    if (j.type == JointType::kFree) {
      J.leftCols<3>().setIdentity();
      continue;
    }
    const int i = joint_of_body_[kb];
    if (i >= 0 && j.type != JointType::kPrismatic) J.col(offset_ + i) = X_W_[kb].R * j.axis;
  }
}

Eigen::Vector3d KinematicRobotModel::BodyPointBias(int b, const Eigen::Vector3d& p_W) const {
  const auto kb = static_cast<size_t>(b);
  const Eigen::Vector3d r = p_W - X_W_[kb].p;
  return a_origin_[kb] + alpha_[kb].cross(r) + w_[kb].cross(w_[kb].cross(r));
}

void KinematicRobotModel::CalcMassMatrix(Eigen::MatrixXd& H) const {
  if (H.rows() != nv_ || H.cols() != nv_) H.resize(nv_, nv_);
  H.setZero();
  Eigen::MatrixXd Jv(3, nv_), Jw(3, nv_);
  for (size_t b = 0; b < robot_.bodies.size(); ++b) {
    const BodyDescription& body = robot_.bodies[b];
    const int bi = static_cast<int>(b);
    BodyPointJacobian(bi, X_W_[b] * body.com, Jv);
    BodyAngularJacobian(bi, Jw);
    const Eigen::Matrix3d I_W = X_W_[b].R * body.inertia * X_W_[b].R.transpose();
    H.noalias() += body.mass * Jv.transpose() * Jv;
    H.noalias() += Jw.transpose() * I_W * Jw;
    if (armature_ && joint_of_body_[b] >= 0)
      H(offset_ + joint_of_body_[b], offset_ + joint_of_body_[b]) += body.joint.armature;
  }
}

void KinematicRobotModel::CalcBias(Eigen::VectorXd& c) const {
  // c = Σ_b Jv_bᵀ m_b (a_b − g) + Jω_bᵀ (I_b α_b + ω_b × I_b ω_b): the generalized forces of the
  // wrenches each body needs for its accelerations at v̇ = 0 against gravity.
  if (c.size() != nv_) c.resize(nv_);
  c.setZero();
  const Eigen::Vector3d g(0, 0, -gravity_);
  Eigen::MatrixXd Jv(3, nv_), Jw(3, nv_);
  for (size_t b = 0; b < robot_.bodies.size(); ++b) {
    const BodyDescription& body = robot_.bodies[b];
    const int bi = static_cast<int>(b);
    const Eigen::Vector3d com_W = X_W_[b] * body.com;
    BodyPointJacobian(bi, com_W, Jv);
    BodyAngularJacobian(bi, Jw);
    const Eigen::Matrix3d I_W = X_W_[b].R * body.inertia * X_W_[b].R.transpose();
    const Eigen::Vector3d f = body.mass * (BodyPointBias(bi, com_W) - g);
    const Eigen::Vector3d tau = I_W * alpha_[b] + w_[b].cross(I_W * w_[b]);
    c.noalias() += Jv.transpose() * f + Jw.transpose() * tau;
  }
}

Eigen::Vector3d KinematicRobotModel::CalcPointPosition(FrameId f,
                                                       const Eigen::Vector3d& p_F) const {
  const NamedFrame& nf = Frame(f);
  return X_W_[static_cast<size_t>(nf.body)] * (nf.X_BF * p_F);
}

void KinematicRobotModel::CalcPointJacobian(FrameId f, const Eigen::Vector3d& p_F,
                                            Eigen::Ref<Eigen::MatrixXd> J) const {
  BodyPointJacobian(Frame(f).body, CalcPointPosition(f, p_F), J);
}

Eigen::Vector3d KinematicRobotModel::CalcPointJdotV(FrameId f, const Eigen::Vector3d& p_F) const {
  return BodyPointBias(Frame(f).body, CalcPointPosition(f, p_F));
}

Eigen::Matrix3d KinematicRobotModel::CalcFrameRotation(FrameId f) const {
  const NamedFrame& nf = Frame(f);
  return X_W_[static_cast<size_t>(nf.body)].R * nf.X_BF.R;
}

Eigen::Vector3d KinematicRobotModel::Com() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t b = 0; b < robot_.bodies.size(); ++b)
    c += robot_.bodies[b].mass * (X_W_[b] * robot_.bodies[b].com);
  return c / total_mass_;
}

void KinematicRobotModel::CalcComJacobian(Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  Eigen::MatrixXd Jb(3, nv_);
  for (size_t b = 0; b < robot_.bodies.size(); ++b) {
    BodyPointJacobian(static_cast<int>(b), X_W_[b] * robot_.bodies[b].com, Jb);
    J += (robot_.bodies[b].mass / total_mass_) * Jb;
  }
}

Eigen::Vector3d KinematicRobotModel::ComJdotV() const {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  for (size_t b = 0; b < robot_.bodies.size(); ++b)
    a += robot_.bodies[b].mass * BodyPointBias(static_cast<int>(b), X_W_[b] * robot_.bodies[b].com);
  return a / total_mass_;
}

Eigen::Vector3d KinematicRobotModel::RelativePointPositionAt(const Eigen::VectorXd& joint_q,
                                                             const std::string& frame,
                                                             const Eigen::Vector3d& p_F,
                                                             const std::string& reference) const {
  if (joint_q.size() != num_joints())
    throw std::invalid_argument("RobotModel: RelativePointPositionAt needs one q per joint");
  const NamedFrame& f = Frame(RequireFrame(frame));
  const NamedFrame& r = Frame(RequireFrame(reference));
  std::vector<Pose> X_W;
  Kinematics(Pose{}, joint_q, X_W);
  const Pose X_WF = X_W[static_cast<size_t>(f.body)] * f.X_BF;
  const Pose X_WR = X_W[static_cast<size_t>(r.body)] * r.X_BF;
  return X_WR.Inverse() * (X_WF * p_F);
}

}  // namespace ukemi::test
