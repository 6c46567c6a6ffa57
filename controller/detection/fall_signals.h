#pragma once
// What the fall detectors, the fall-direction estimator and the impact predictor read each
// control tick (thesis §1.3, §2.3.1, §3.5.1): plain world-frame quantities, no robot model.
// The controller fills one FallSignals per tick from the RobotModel and the sensors.
#include <Eigen/Core>
#include <vector>

namespace ukemi::detection {

/// Standard gravity [m/s²], the default magnitude.
inline constexpr double kStandardGravity = 9.81;

struct FallSignals {
  double t = 0.0;  ///< Time [s].
  /// Gravity vector, world frame [m/s²] (W: z up, so (0, 0, −9.81)).
  Eigen::Vector3d gravity_W{0.0, 0.0, -kStandardGravity};

  /// Torso (or IMU body) orientation R_WTorso.
  Eigen::Matrix3d R_WTorso = Eigen::Matrix3d::Identity();
  /// The torso's "up" axis (head direction when standing), torso frame. Need not be unit.
  Eigen::Vector3d up_Torso = Eigen::Vector3d::UnitZ();
  /// The torso's "forward" axis (facing direction), torso frame: d^t of §2.3.1 is its
  /// projection on the gravity-orthogonal plane. Need not be unit.
  Eigen::Vector3d forward_Torso = Eigen::Vector3d::UnitX();

  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();  ///< CoM position, world [m].
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();  ///< CoM velocity, world [m/s].

  /// IMU specific force (accelerometer reading: a − g), IMU frame [m/s²]. Only its norm is
  /// used; the default is the reading of an IMU at rest under standard gravity.
  Eigen::Vector3d specific_force_Imu{0.0, 0.0, kStandardGravity};

  /// World positions of the robot's contact points currently touching the environment
  /// (e.g. the foot contact spheres' lowest points). Empty in the air.
  std::vector<Eigen::Vector3d> support_points_W;

  /// The support plane under the robot (the ground, or the surface the feet stand on): a
  /// point and the unit normal, world. Used for the CoM height of the capture point.
  Eigen::Vector3d support_plane_point_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d support_plane_normal_W = Eigen::Vector3d::UnitZ();
};

/// An orthonormal frame of the plane orthogonal to gravity ("gravity orthogonal plan",
/// §2.3.1), with `up` = −gravity/‖gravity‖ and e1 × e2 = up. For gravity along −z, e1 = x
/// and e2 = y, so the 2-D coordinates are the world (x, y).
struct HorizontalFrame {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();
  double g = kStandardGravity;  ///< ‖gravity‖ [m/s²] (0 without gravity; up is then +z).

  static HorizontalFrame FromGravity(const Eigen::Vector3d& gravity_W);

  /// Coordinates of a world point (or vector) projected along gravity on the plane.
  Eigen::Vector2d Project(const Eigen::Vector3d& p_W) const { return {p_W.dot(e1), p_W.dot(e2)}; }
  /// The horizontal world vector of 2-D plane coordinates.
  Eigen::Vector3d Lift(const Eigen::Vector2d& x) const { return x.x() * e1 + x.y() * e2; }
  /// The component of a world vector orthogonal to gravity.
  Eigen::Vector3d Horizontal(const Eigen::Vector3d& v_W) const { return v_W - v_W.dot(up) * up; }
};

}  // namespace ukemi::detection
