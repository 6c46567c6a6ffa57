#pragma once
// The robot as a controller sees it (DESIGN.md §2): rigid-body quantities at the current state,
// in world coordinates, with no Simbody types. Generalized speeds v: for a floating base, the
// first 6 are the base's angular velocity then linear velocity (world frame, at the base
// origin), then one per joint in joint order; q likewise (base as quaternion w,x,y,z + position).
// Filled by the engine from SimbodyMatterSubsystem (see SimbodyRobotModel).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace ukemi {

class RobotModel {
 public:
  virtual ~RobotModel() = default;

  virtual int nv() const = 0;             ///< Generalized speeds.
  virtual int num_joints() const = 0;     ///< Actuated joints.
  virtual int joint_velocity_offset() const = 0;  ///< Index in v of the first joint (6 or 0).
  virtual const std::vector<std::string>& joint_names() const = 0;
  virtual const Eigen::VectorXd& joint_lower() const = 0;     ///< [rad or m]
  virtual const Eigen::VectorXd& joint_upper() const = 0;
  virtual const Eigen::VectorXd& joint_effort() const = 0;    ///< τ_max (inf: unlimited)
  virtual const Eigen::VectorXd& joint_velocity_limit() const = 0;
  virtual double total_mass() const = 0;

  /// All generalized speeds v (nv), in the layout above.
  virtual Eigen::VectorXd generalized_velocity() const = 0;
  /// Joint positions and speeds at the current state.
  virtual Eigen::VectorXd joint_q() const = 0;
  virtual Eigen::VectorXd joint_qd() const = 0;

  /// Joint-space mass matrix H (nv × nv) (thesis Eq. 1.1).
  virtual Eigen::MatrixXd MassMatrix() const = 0;
  /// Bias c = Coriolis/centrifugal + gravity, so that H v̇ + c = Sᵀτ + Jᵀf (Eq. 1.1).
  virtual Eigen::VectorXd Bias() const = 0;
  /// Whether a frame of this name exists (body, merged link or named frame).
  virtual bool HasFrame(const std::string& frame) const = 0;
  /// World position of a point given in a named frame.
  virtual Eigen::Vector3d PointPosition(const std::string& frame,
                                        const Eigen::Vector3d& p_F) const = 0;
  /// Translational Jacobian (3 × nv) of that point, world frame: v_WP = J v.
  virtual Eigen::MatrixXd PointJacobian(const std::string& frame,
                                        const Eigen::Vector3d& p_F) const = 0;
  /// J̇v of that point (3), world frame.
  virtual Eigen::Vector3d PointJdotV(const std::string& frame,
                                     const Eigen::Vector3d& p_F) const = 0;
  /// Orientation R_WF of a named frame.
  virtual Eigen::Matrix3d FrameRotation(const std::string& frame) const = 0;
  /// Center of mass and its translational Jacobian (3 × nv), world frame.
  virtual Eigen::Vector3d Com() const = 0;
  virtual Eigen::MatrixXd ComJacobian() const = 0;
  /// J̇v of the center of mass (3), world frame.
  virtual Eigen::Vector3d ComJdotV() const = 0;
  /// Position of a point of `frame`, expressed in `reference`'s coordinates, with the joints at
  /// `joint_q` (num_joints()); the base pose does not matter. For precomputations at other
  /// configurations than the current one (arm workspaces); far slower than PointPosition.
  virtual Eigen::Vector3d RelativePointPositionAt(const Eigen::VectorXd& joint_q,
                                                  const std::string& frame,
                                                  const Eigen::Vector3d& p_F,
                                                  const std::string& reference) const = 0;
};

}  // namespace ukemi
