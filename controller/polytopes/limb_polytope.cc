#include "controller/polytopes/limb_polytope.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace ukemi::polytopes {

LimbDynamics ComputeLimbDynamics(const RobotModel& model, const std::string& frame,
                                 const Eigen::Vector3d& p_F, const std::vector<int>& joints) {
  if (!model.HasFrame(frame))
    throw std::invalid_argument("ComputeLimbDynamics: no frame '" + frame + "' in the model");
  if (joints.empty())
    throw std::invalid_argument("ComputeLimbDynamics: the limb of '" + frame + "' has no joint");
  for (int j : joints) {
    if (j < 0 || j >= model.num_joints()) {
      throw std::invalid_argument("ComputeLimbDynamics: joint index " + std::to_string(j) +
                                  " out of range [0, " + std::to_string(model.num_joints()) + ")");
    }
  }
  const int n = static_cast<int>(joints.size());
  const int off = model.joint_velocity_offset();
  const Eigen::MatrixXd H = model.MassMatrix();
  const Eigen::VectorXd bias = model.Bias();
  const Eigen::MatrixXd J = model.PointJacobian(frame, p_F);

  LimbDynamics out;
  out.joints = joints;
  out.H.resize(n, n);
  out.c.resize(n);
  out.J.resize(3, n);
  for (int a = 0; a < n; ++a) {
    const int va = off + joints[static_cast<std::size_t>(a)];
    out.c(a) = bias(va);
    out.J.col(a) = J.col(va);
    for (int b = 0; b < n; ++b) out.H(a, b) = H(va, off + joints[static_cast<std::size_t>(b)]);
  }
  out.Jdot_qdot = model.PointJdotV(frame, p_F);

  // H_c is a principal block of the SPD mass matrix: SPD, Cholesky.
  const Eigen::LLT<Eigen::MatrixXd> llt(out.H);
  if (llt.info() != Eigen::Success)
    throw std::runtime_error("ComputeLimbDynamics: the limb's mass-matrix block is not SPD");
  const Eigen::MatrixXd Hinv_Jt = llt.solve(out.J.transpose());  // H_c⁻¹ J_cᵀ (n × 3).
  const Eigen::Matrix3d A = out.J * Hinv_Jt;                     // Λ_c⁻¹ (Eq. 4.6).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (A + A.transpose()));
  const Eigen::Vector3d lambda = eig.eigenvalues();
  Eigen::Vector3d inv = Eigen::Vector3d::Zero();
  out.rank = 0;
  for (int i = 0; i < 3; ++i) {
    if (lambda(i) > kSingularRatio * lambda(2) && lambda(i) > 0.0) {
      inv(i) = 1.0 / lambda(i);
      ++out.rank;
    }
  }
  out.Lambda = eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
  // J_c H_c⁻¹ = (H_c⁻¹ J_cᵀ)ᵀ (H_c symmetric).
  out.C = -out.Lambda * Hinv_Jt.transpose();                           // Eq. 4.6
  out.d = out.Lambda * (Hinv_Jt.transpose() * out.c - out.Jdot_qdot);  // Eq. 4.6
  return out;
}

ContactPolytope ComputeContactPolytope(const LimbDynamics& limb, const Eigen::VectorXd& tau_lo,
                                       const Eigen::VectorXd& tau_hi, const Eigen::Vector3d& normal,
                                       double friction, int generators) {
  ContactPolytope out;
  out.limb = limb;
  out.tau_lo = tau_lo;
  out.tau_hi = tau_hi;
  out.cone = FrictionCone(normal, friction, generators);
  out.actuation = BoxImage(limb.C, limb.d, tau_lo, tau_hi);  // Eq. 4.6–4.8
  out.feasible = Intersect(out.actuation, out.cone);
  return out;
}

ContactPolytope ComputeContactPolytope(const RobotModel& model, const std::string& frame,
                                       const Eigen::Vector3d& p_F, const std::vector<int>& joints,
                                       const Eigen::Vector3d& normal, double friction,
                                       int generators) {
  LimbDynamics limb = ComputeLimbDynamics(model, frame, p_F, joints);
  Eigen::VectorXd tau_hi(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t a = 0; a < joints.size(); ++a)
    tau_hi(static_cast<Eigen::Index>(a)) = model.joint_effort()(joints[a]);
  return ComputeContactPolytope(limb, -tau_hi, tau_hi, normal, friction, generators);  // Eq. 4.7
}

std::vector<int> JointIndices(const RobotModel& model, const std::vector<std::string>& names) {
  const auto& all = model.joint_names();
  std::vector<int> out;
  for (const std::string& name : names) {
    int found = -1;
    for (std::size_t j = 0; j < all.size(); ++j)
      if (all[j] == name) found = static_cast<int>(j);
    if (found < 0)
      throw std::invalid_argument("JointIndices: no joint '" + name + "' in the model");
    out.push_back(found);
  }
  return out;
}

}  // namespace ukemi::polytopes
