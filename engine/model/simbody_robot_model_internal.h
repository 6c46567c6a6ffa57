#pragma once
// RobotModel filled from Simbody's SimbodyMatterSubsystem at a given State. Internal to the
// engine: controllers see only RobotModel (robot_model.h).
//
// The tick's queries allocate nothing. Simbody's own matrix calls (calcM, calcStationJacobian,
// calcResidualForce..., calcBiasForStationJacobian) allocate work space at every call, so the
// queries are written here from what a realized State already caches: the bodies' transforms
// and velocities, their Coriolis accelerations and velocity-dependent inertial forces. The mass
// matrix is the composite-rigid-body algorithm, the bias the recursive Newton-Euler backward
// pass, the Jacobians the joint axes (Featherstone, Rigid Body Dynamics Algorithms, ch. 6, 5).
// simbody_robot_model_test.cc checks each against Simbody's own call.
#include <Simbody.h>

#include <map>

#include "engine/model/robot_model.h"
#include "engine/robot/robot_description.h"

namespace ukemi {

class SimbodyRobotModel final : public RobotModel {
 public:
  /// `mobods[b]` is the mobilized body of robot.bodies[b]; `state` must outlive the model and
  /// be realized to at least Stage::Velocity before queries (World does this at each tick).
  /// `effort_scale` multiplies the joints' effort limits (RobotSpec::effort_scale).
  /// `armature` (one per joint, or empty: none) is the reflected rotor inertia Simbody adds to
  /// the joint's diagonal of M, so that M here is the simulated one.
  SimbodyRobotModel(const SimTK::SimbodyMatterSubsystem& matter, const RobotDescription& robot,
                    std::vector<SimTK::MobilizedBodyIndex> mobods, double gravity,
                    double effort_scale = 1.0, Eigen::VectorXd armature = {});
  void set_state(const SimTK::State* state);
  // For tests that hold the queries against Simbody's own calls.
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const SimTK::State& state() const { return *state_; }

  int nv() const override { return nv_; }
  int num_joints() const override { return static_cast<int>(joint_names_.size()); }
  int joint_velocity_offset() const override { return fixed_base_ ? 0 : 6; }
  const std::vector<std::string>& joint_names() const override { return joint_names_; }
  const Eigen::VectorXd& joint_lower() const override { return lower_; }
  const Eigen::VectorXd& joint_upper() const override { return upper_; }
  const Eigen::VectorXd& joint_effort() const override { return effort_; }
  const Eigen::VectorXd& joint_velocity_limit() const override { return velocity_; }
  double total_mass() const override { return total_mass_; }
  const Eigen::VectorXd& generalized_velocity() const override;
  const Eigen::VectorXd& joint_q() const override;
  const Eigen::VectorXd& joint_qd() const override;
  FrameId FindFrame(const std::string& frame) const override;
  void CalcMassMatrix(Eigen::MatrixXd& H) const override;
  void CalcBias(Eigen::VectorXd& c) const override;
  Eigen::Vector3d CalcPointPosition(FrameId f, const Eigen::Vector3d& p_F) const override;
  void CalcPointJacobian(FrameId f, const Eigen::Vector3d& p_F,
                         Eigen::Ref<Eigen::MatrixXd> J) const override;
  Eigen::Vector3d CalcPointJdotV(FrameId f, const Eigen::Vector3d& p_F) const override;
  Eigen::Matrix3d CalcFrameRotation(FrameId f) const override;
  Eigen::Vector3d Com() const override;
  void CalcComJacobian(Eigen::Ref<Eigen::MatrixXd> J) const override;
  Eigen::Vector3d ComJdotV() const override;
  Eigen::Vector3d RelativePointPositionAt(const Eigen::VectorXd& joint_q, const std::string& frame,
                                          const Eigen::Vector3d& p_F,
                                          const std::string& reference) const override;

 private:
  enum class Dofs { kNone, kFree, kRevolute, kPrismatic };
  /// A robot body as the queries walk the tree: its parent, its mobilizer's speeds and what it
  /// weighs (body frame: the URDF link's, whose origin is on the joint axis).
  struct Body {
    SimTK::MobilizedBodyIndex mobod;
    int parent = -1;
    Dofs dofs = Dofs::kNone;
    int u = -1;          ///< Index in v of the first speed; −1: none.
    int joint = -1;      ///< Index among the joints; −1: free or weld.
    SimTK::Vec3 axis_B;  ///< Unit joint axis, body frame.
    double mass = 0;
    SimTK::Vec3 com_B;           ///< Mass centre, body frame.
    SimTK::Mat33 inertia_com_B;  ///< About the mass centre, body frame.
  };
  struct FrameRef {
    int body = -1;  ///< Index in bodies_.
    SimTK::Transform X_BF;
  };
  using Spatial = Eigen::Matrix<double, 6, 1>;   // (angular; linear)
  using Inertia6 = Eigen::Matrix<double, 6, 6>;  // About a point, world axes.

  const FrameRef& Frame(FrameId f) const { return frames_[static_cast<size_t>(f.index)]; }
  const FrameRef& Frame(const std::string& name) const { return Frame(RequireFrame(name)); }
  const SimTK::MobilizedBody& Mobod(int b) const {
    return matter_.getMobilizedBody(bodies_[static_cast<size_t>(b)].mobod);
  }
  /// J̇v of a point of body b given from the body's origin in world axes (r_W).
  SimTK::Vec3 BodyPointJdotV(int b, const SimTK::Vec3& r_W) const;
  /// The motion subspace of speed k (0..5 for a free base, 0 otherwise) of body b, as a spatial
  /// velocity at the world point P.
  Spatial MotionColumn(int b, int k, const SimTK::Vec3& P) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  const SimTK::State* state_ = nullptr;
  mutable SimTK::State scratch_;  // RelativePointPositionAt's configuration.
  std::vector<Body> bodies_;
  std::vector<int> joint_body_;  ///< Per joint, its body.
  std::vector<std::string> joint_names_;
  std::vector<FrameRef> frames_;            // By FrameId.
  std::map<std::string, int> frame_index_;  // Name → FrameId::index.
  Eigen::VectorXd lower_, upper_, effort_, velocity_, armature_;
  double total_mass_ = 0;
  double gravity_ = 9.81;
  bool fixed_base_ = false;
  int nv_ = 0;
  // The state views and the queries' work space, sized once: no allocation per tick.
  mutable Eigen::VectorXd v_, q_, qd_;
  mutable std::vector<Inertia6, Eigen::aligned_allocator<Inertia6>> composite_;
  mutable std::vector<Spatial, Eigen::aligned_allocator<Spatial>> motion_;  ///< Per speed.
  mutable std::vector<SimTK::SpatialVec> wrench_;  ///< (moment at the body origin; force)
  mutable std::vector<double> subtree_mass_;
  mutable std::vector<SimTK::Vec3> subtree_moment_;  ///< Σ m c over the subtree, world.
};

}  // namespace ukemi
