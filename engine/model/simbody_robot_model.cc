#include <limits>
#include <stdexcept>

#include "engine/model/simbody_robot_model_internal.h"

namespace ukemi {
namespace {

Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Vec3 ToSimTK(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Eigen::MatrixXd ToEigen(const SimTK::Matrix& M) {
  Eigen::MatrixXd out(M.nrow(), M.ncol());
  for (int i = 0; i < M.nrow(); ++i)
    for (int j = 0; j < M.ncol(); ++j) out(i, j) = M(i, j);
  return out;
}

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
    frames_[f.name] = FrameRef{mobods_[static_cast<size_t>(f.body)], SimTK::Transform(R, ToSimTK(f.X_BF.p))};
  }
}

const SimbodyRobotModel::FrameRef& SimbodyRobotModel::Frame(const std::string& name) const {
  auto it = frames_.find(name);
  if (it == frames_.end()) throw std::invalid_argument("RobotModel: unknown frame '" + name + "'");
  return it->second;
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

Eigen::MatrixXd SimbodyRobotModel::MassMatrix() const {
  SimTK::Matrix M;
  matter_.calcM(*state_, M);
  return ToEigen(M);
}

Eigen::VectorXd SimbodyRobotModel::Bias() const {
  // c = C(q, v) − g(q): Simbody's inverse dynamics with v̇ = 0 and gravity as the applied force.
  SimTK::Vector_<SimTK::SpatialVec> gravity(matter_.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  for (const auto& mbx : mobods_) {
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(mbx);
    const SimTK::MassProperties& mp = mb.getBodyMassProperties(*state_);
    const SimTK::Vec3 f(0, 0, -mp.getMass() * gravity_);
    const SimTK::Vec3 r_W = mb.getBodyRotation(*state_) * mp.getMassCenter();
    gravity[mbx] = SimTK::SpatialVec(r_W % f, f);
  }
  SimTK::Vector residual;
  matter_.calcResidualForceIgnoringConstraints(*state_, SimTK::Vector(), gravity, SimTK::Vector(), residual);
  Eigen::VectorXd c(residual.size());
  for (int i = 0; i < residual.size(); ++i) c(i) = residual[i];
  return c;
}

Eigen::Vector3d SimbodyRobotModel::PointPosition(const std::string& frame, const Eigen::Vector3d& p_F) const {
  const FrameRef& f = Frame(frame);
  return ToEigen(matter_.getMobilizedBody(f.mobod).getBodyTransform(*state_) * (f.X_BF * ToSimTK(p_F)));
}

Eigen::MatrixXd SimbodyRobotModel::PointJacobian(const std::string& frame, const Eigen::Vector3d& p_F) const {
  const FrameRef& f = Frame(frame);
  SimTK::Matrix J;
  matter_.calcStationJacobian(*state_, f.mobod, f.X_BF * ToSimTK(p_F), J);
  return ToEigen(J);
}

Eigen::Vector3d SimbodyRobotModel::PointJdotV(const std::string& frame, const Eigen::Vector3d& p_F) const {
  const FrameRef& f = Frame(frame);
  return ToEigen(matter_.calcBiasForStationJacobian(*state_, f.mobod, f.X_BF * ToSimTK(p_F)));
}

Eigen::Matrix3d SimbodyRobotModel::FrameRotation(const std::string& frame) const {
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

Eigen::MatrixXd SimbodyRobotModel::ComJacobian() const {
  // J_com = Σ m_b J_b(com_b) / M over the robot's bodies. Row r is J_comᵀ e_r: the generalized
  // force of the forces (m_b / M) e_r at the bodies' mass centres, one Jacobian-transpose product
  // (O(n)) per row; calcStationJacobian over all bodies costs one per body and row (3 × nb).
  std::vector<double> masses;
  std::vector<SimTK::Vec3> com_W;  // Each body's mass centre from its origin, in Ground.
  double m = 0;
  for (const auto& mbx : mobods_) {
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(mbx);
    const SimTK::MassProperties& mp = mb.getBodyMassProperties(*state_);
    masses.push_back(mp.getMass());
    com_W.push_back(mb.getBodyRotation(*state_) * mp.getMassCenter());
    m += mp.getMass();
  }
  SimTK::Vector_<SimTK::SpatialVec> forces(matter_.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  SimTK::Vector row;
  Eigen::MatrixXd J(3, matter_.getNumMobilities());
  for (int r = 0; r < 3; ++r) {
    for (size_t b = 0; b < mobods_.size(); ++b) {
      SimTK::Vec3 f(0);
      f[r] = masses[b] / m;
      forces[mobods_[b]] = SimTK::SpatialVec(com_W[b] % f, f);
    }
    matter_.multiplyBySystemJacobianTranspose(*state_, forces, row);
    for (int c = 0; c < row.size(); ++c) J(r, c) = row[c];
  }
  return J;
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
