#pragma once
// The robot as a controller sees it (DESIGN.md §2): rigid-body quantities at the current state,
// in world coordinates, with no Simbody types. Generalized speeds v: for a floating base, the
// first 6 are the base's angular velocity then linear velocity (world frame, at the base
// origin), then one per joint in joint order; q likewise (base as quaternion w,x,y,z + position).
// Filled by the engine from SimbodyMatterSubsystem (see SimbodyRobotModel).
//
// The queries of a control tick write into storage the caller keeps (TSID's and Drake's way):
// frames are resolved once to a FrameId, and the Calc* methods fill matrices of the right size
// without allocating. The string-named, value-returning forms below them are conveniences for
// set-up code and tests; they resolve the name and allocate on every call.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace ukemi {

/// A frame resolved once by RobotModel::FindFrame (body, merged link or named frame).
struct FrameId {
  int index = -1;
  bool valid() const { return index >= 0; }
};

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

  /// All generalized speeds v (nv), in the layout above. The three state views return storage
  /// the model keeps and refills at each call: copy what must outlive a change of state.
  virtual const Eigen::VectorXd& generalized_velocity() const = 0;
  /// Joint positions and speeds at the current state.
  virtual const Eigen::VectorXd& joint_q() const = 0;
  virtual const Eigen::VectorXd& joint_qd() const = 0;

  /// The frame of this name; an invalid id when there is none.
  virtual FrameId FindFrame(const std::string& frame) const = 0;
  /// Joint-space mass matrix H (nv × nv) (thesis Eq. 1.1) into `H`, resized only if its size
  /// is not nv × nv.
  virtual void CalcMassMatrix(Eigen::MatrixXd& H) const = 0;
  /// Bias c = Coriolis/centrifugal + gravity, so that H v̇ + c = Sᵀτ + Jᵀf (Eq. 1.1), into `c`
  /// (resized only if its size is not nv).
  virtual void CalcBias(Eigen::VectorXd& c) const = 0;
  /// World position of a point given in frame `f` (valid).
  virtual Eigen::Vector3d CalcPointPosition(FrameId f, const Eigen::Vector3d& p_F) const = 0;
  /// Translational Jacobian of that point, world frame (v_WP = J v), into `J` (3 × nv: a matrix
  /// or a block of one).
  virtual void CalcPointJacobian(FrameId f, const Eigen::Vector3d& p_F,
                                 Eigen::Ref<Eigen::MatrixXd> J) const = 0;
  /// J̇v of that point (3), world frame.
  virtual Eigen::Vector3d CalcPointJdotV(FrameId f, const Eigen::Vector3d& p_F) const = 0;
  /// Orientation R_WF of frame `f`.
  virtual Eigen::Matrix3d CalcFrameRotation(FrameId f) const = 0;
  /// Center of mass, world frame.
  virtual Eigen::Vector3d Com() const = 0;
  /// The CoM's translational Jacobian, world frame, into `J` (3 × nv).
  virtual void CalcComJacobian(Eigen::Ref<Eigen::MatrixXd> J) const = 0;
  /// J̇v of the center of mass (3), world frame.
  virtual Eigen::Vector3d ComJdotV() const = 0;
  /// Position of a point of `frame`, expressed in `reference`'s coordinates, with the joints at
  /// `joint_q` (num_joints()); the base pose does not matter. For precomputations at other
  /// configurations than the current one (arm workspaces); far slower than CalcPointPosition.
  virtual Eigen::Vector3d RelativePointPositionAt(const Eigen::VectorXd& joint_q,
                                                  const std::string& frame,
                                                  const Eigen::Vector3d& p_F,
                                                  const std::string& reference) const = 0;

  // Conveniences (allocate; a name is resolved at each call and throws std::invalid_argument
  // when unknown).
  bool HasFrame(const std::string& frame) const { return FindFrame(frame).valid(); }
  Eigen::MatrixXd MassMatrix() const;
  Eigen::VectorXd Bias() const;
  Eigen::Vector3d PointPosition(const std::string& frame, const Eigen::Vector3d& p_F) const;
  Eigen::MatrixXd PointJacobian(const std::string& frame, const Eigen::Vector3d& p_F) const;
  Eigen::Vector3d PointJdotV(const std::string& frame, const Eigen::Vector3d& p_F) const;
  Eigen::Matrix3d FrameRotation(const std::string& frame) const;
  Eigen::MatrixXd ComJacobian() const;
  /// FindFrame that throws std::invalid_argument("RobotModel: unknown frame 'NAME'").
  FrameId RequireFrame(const std::string& frame) const;
};

}  // namespace ukemi
