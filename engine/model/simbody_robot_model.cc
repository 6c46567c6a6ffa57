#include <limits>
#include <stdexcept>

#include "engine/model/simbody_robot_model_internal.h"

namespace ukemi {
namespace {

Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Vec3 ToSimTK(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

SimbodyRobotModel::SimbodyRobotModel(const SimTK::SimbodyMatterSubsystem& matter,
                                     const RobotDescription& robot,
                                     std::vector<SimTK::MobilizedBodyIndex> mobods, double gravity,
                                     double effort_scale)
    : matter_(matter), mobods_(std::move(mobods)), gravity_(gravity), fixed_base_(robot.fixed_base) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lo, hi, ef, ve;
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    const auto& j = robot.bodies[b].joint;
    total_mass_ += robot.bodies[b].mass;
    if (j.type == JointType::kFree || j.type == JointType::kWeld) continue;
    joint_names_.push_back(j.name);
    joint_mobods_.push_back(mobods_[b]);
    lo.push_back(j.has_limits ? j.lower : -inf);
    hi.push_back(j.has_limits ? j.upper : inf);
    ef.push_back(j.effort > 0 ? j.effort * effort_scale : inf);
    ve.push_back(j.velocity > 0 ? j.velocity : inf);
  }
  auto vec = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
  };
  lower_ = vec(lo);
  upper_ = vec(hi);
  effort_ = vec(ef);
  velocity_ = vec(ve);
  for (const auto& f : robot.frames) {
    const SimTK::Rotation R(SimTK::Mat33(f.X_BF.R(0, 0), f.X_BF.R(0, 1), f.X_BF.R(0, 2),
                                                   f.X_BF.R(1, 0), f.X_BF.R(1, 1), f.X_BF.R(1, 2),
                                                   f.X_BF.R(2, 0), f.X_BF.R(2, 1), f.X_BF.R(2, 2)));
    const FrameRef ref{mobods_[static_cast<size_t>(f.body)],
                       SimTK::Transform(R, ToSimTK(f.X_BF.p))};
    const auto [it, added] = frame_index_.try_emplace(f.name, static_cast<int>(frames_.size()));
    if (added)
      frames_.push_back(ref);
    else
      frames_[static_cast<size_t>(it->second)] = ref;  // A later frame of the same name wins.
  }
  body_masses_.reserve(mobods_.size());
  body_com_W_.reserve(mobods_.size());
}

FrameId SimbodyRobotModel::FindFrame(const std::string& frame) const {
  const auto it = frame_index_.find(frame);
  return it == frame_index_.end() ? FrameId{} : FrameId{it->second};
}

int SimbodyRobotModel::nv() const { return state_->getNU(); }

Eigen::VectorXd SimbodyRobotModel::generalized_velocity() const {
  const SimTK::Vector& u = state_->getU();
  Eigen::VectorXd v(u.size());
  for (int i = 0; i < u.size(); ++i) v(i) = u[i];
  return v;
}

Eigen::VectorXd SimbodyRobotModel::joint_q() const {
  Eigen::VectorXd q(num_joints());
  for (int j = 0; j < num_joints(); ++j)
    q(j) = matter_.getMobilizedBody(joint_mobods_[static_cast<size_t>(j)]).getOneQ(*state_, SimTK::MobilizerQIndex(0));
  return q;
}

Eigen::VectorXd SimbodyRobotModel::joint_qd() const {
  Eigen::VectorXd qd(num_joints());
  for (int j = 0; j < num_joints(); ++j)
    qd(j) = matter_.getMobilizedBody(joint_mobods_[static_cast<size_t>(j)]).getOneU(*state_, SimTK::MobilizerUIndex(0));
  return qd;
}

void SimbodyRobotModel::CalcMassMatrix(Eigen::MatrixXd& H) const {
  matter_.calcM(*state_, M_);
  H.resize(M_.nrow(), M_.ncol());  // No allocation when already of this size.
  for (int i = 0; i < M_.nrow(); ++i)
    for (int j = 0; j < M_.ncol(); ++j) H(i, j) = M_(i, j);
}

void SimbodyRobotModel::CalcBias(Eigen::VectorXd& c) const {
  // c = C(q, v) − g(q): Simbody's inverse dynamics with v̇ = 0 and gravity as the applied force.
  // Only the robot's bodies get a force; the others (Ground) stay zero from the first call.
  if (body_forces_.size() != matter_.getNumBodies()) body_forces_.resize(matter_.getNumBodies());
  body_forces_.setToZero();
  for (const auto& mbx : mobods_) {
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(mbx);
    const SimTK::MassProperties& mp = mb.getBodyMassProperties(*state_);
    const SimTK::Vec3 f(0, 0, -mp.getMass() * gravity_);
    const SimTK::Vec3 r_W = mb.getBodyRotation(*state_) * mp.getMassCenter();
    body_forces_[mbx] = SimTK::SpatialVec(r_W % f, f);
  }
  static const SimTK::Vector kNone;
  matter_.calcResidualForceIgnoringConstraints(*state_, kNone, body_forces_, kNone, residual_);
  c.resize(residual_.size());
  for (int i = 0; i < residual_.size(); ++i) c(i) = residual_[i];
}

Eigen::Vector3d SimbodyRobotModel::CalcPointPosition(FrameId frame,
                                                     const Eigen::Vector3d& p_F) const {
  const FrameRef& f = Frame(frame);
  return ToEigen(matter_.getMobilizedBody(f.mobod).getBodyTransform(*state_) * (f.X_BF * ToSimTK(p_F)));
}

void SimbodyRobotModel::CalcPointJacobian(FrameId frame, const Eigen::Vector3d& p_F,
                                          Eigen::Ref<Eigen::MatrixXd> J) const {
  const FrameRef& f = Frame(frame);
  matter_.calcStationJacobian(*state_, f.mobod, f.X_BF * ToSimTK(p_F), J_);
  for (int i = 0; i < J_.nrow(); ++i)
    for (int j = 0; j < J_.ncol(); ++j) J(i, j) = J_(i, j);
}

Eigen::Vector3d SimbodyRobotModel::CalcPointJdotV(FrameId frame, const Eigen::Vector3d& p_F) const {
  const FrameRef& f = Frame(frame);
  return ToEigen(matter_.calcBiasForStationJacobian(*state_, f.mobod, f.X_BF * ToSimTK(p_F)));
}

Eigen::Matrix3d SimbodyRobotModel::CalcFrameRotation(FrameId frame) const {
  const FrameRef& f = Frame(frame);
  const SimTK::Rotation R = matter_.getMobilizedBody(f.mobod).getBodyRotation(*state_) * f.X_BF.R();
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = R.asMat33()(i, j);
  return out;
}

Eigen::Vector3d SimbodyRobotModel::Com() const {
  return ToEigen(matter_.calcSystemMassCenterLocationInGround(*state_));
}

void SimbodyRobotModel::CalcComJacobian(Eigen::Ref<Eigen::MatrixXd> J) const {
  // J_com = Σ m_b J_b(com_b) / M over the robot's bodies. Row r is J_comᵀ e_r: the generalized
  // force of the forces (m_b / M) e_r at the bodies' mass centres, one Jacobian-transpose product
  // (O(n)) per row; calcStationJacobian over all bodies costs one per body and row (3 × nb).
  body_masses_.clear();
  body_com_W_.clear();  // Each body's mass centre from its origin, in Ground.
  double m = 0;
  for (const auto& mbx : mobods_) {
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(mbx);
    const SimTK::MassProperties& mp = mb.getBodyMassProperties(*state_);
    body_masses_.push_back(mp.getMass());
    body_com_W_.push_back(mb.getBodyRotation(*state_) * mp.getMassCenter());
    m += mp.getMass();
  }
  if (body_forces_.size() != matter_.getNumBodies()) body_forces_.resize(matter_.getNumBodies());
  body_forces_.setToZero();
  for (int r = 0; r < 3; ++r) {
    for (size_t b = 0; b < mobods_.size(); ++b) {
      SimTK::Vec3 f(0);
      f[r] = body_masses_[b] / m;
      body_forces_[mobods_[b]] = SimTK::SpatialVec(body_com_W_[b] % f, f);
    }
    matter_.multiplyBySystemJacobianTranspose(*state_, body_forces_, row_);
    for (int c = 0; c < row_.size(); ++c) J(r, c) = row_[c];
  }
}

Eigen::Vector3d SimbodyRobotModel::ComJdotV() const {
  // J̇v_com = Σ m_b (J̇v)_b(com_b) / M.
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();
  double m = 0;
  for (const auto& mbx : mobods_) {
    const SimTK::MassProperties& mp = matter_.getMobilizedBody(mbx).getBodyMassProperties(*state_);
    acc += mp.getMass() * ToEigen(matter_.calcBiasForStationJacobian(*state_, mbx, mp.getMassCenter()));
    m += mp.getMass();
  }
  return acc / m;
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
    matter_.getMobilizedBody(joint_mobods_[static_cast<size_t>(j)])
        .setOneQ(scratch_, SimTK::MobilizerQIndex(0), joint_q(j));
  matter_.getSystem().realize(scratch_, SimTK::Stage::Position);
  const SimTK::Transform X_WF = matter_.getMobilizedBody(f.mobod).getBodyTransform(scratch_) * f.X_BF;
  const SimTK::Transform X_WR = matter_.getMobilizedBody(r.mobod).getBodyTransform(scratch_) * r.X_BF;
  return ToEigen(~X_WR * (X_WF * ToSimTK(p_F)));
}

}  // namespace ukemi
