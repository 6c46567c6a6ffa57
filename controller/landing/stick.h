#pragma once
// The falling robot as a rigid stick and the shoulders' circles (thesis §3.2.1, Fig. 3.2).
//
// §3.2.1: "We approximate the robot as rigid stick that is falling. This stick lives in the
// plane defined by a contact point (if any, or a projection of the nearest point from feet),
// the fall direction vector and the gravity vector. The length of the stick is set to the
// distance between the latter point and the middle of the two shoulders. [...] The shoulders'
// trajectories are directly computed from it". Both are plain functions of the current points:
// the controller calls them again at every tick.
#include <Eigen/Core>

#include "controller/landing/surface.h"

namespace ukemi::landing {

/// The stick of §3.2.1: pivot → shoulders' midpoint, rotating about a horizontal axis through
/// the pivot, in the fall direction.
struct StickModel {
  bool valid = false;  ///< False if the fall direction has no horizontal part or gravity is 0.
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  ///< Contact point or feet pivot, world.
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();    ///< Midpoint of the two shoulders, world.
  double length = 0.0;                              ///< |pivot → tip| [m] (§3.2.1).
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();    ///< −gravity / |gravity|.
  /// d^f projected on the plane orthogonal to gravity, normalised (§2.3.1, Eq. 2.2 gives d^f).
  Eigen::Vector3d fall_direction = Eigen::Vector3d::UnitX();
  /// Unit rotation axis through `pivot`: up × fall_direction = normalise(d^f × g), i.e. the
  /// brief's gravity × d^f with the sign chosen so that a positive rotation about it carries a
  /// point above the pivot toward +d^f and a point ahead of it downward. It is also the normal
  /// of the stick's plane (spanned by d^f and g through the pivot).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  /// Signed angle [rad] of the stick from `up`, positive toward d^f, measured in the stick's
  /// plane (the tip projected on it): 0 upright, π/2 lying ahead on a level ground.
  double tilt = 0.0;
};

/// Builds the stick from the current points (§3.2.1). `fall_direction` need not be unit nor
/// horizontal (its component along gravity is dropped).
StickModel MakeStickModel(const Eigen::Vector3d& pivot, const Eigen::Vector3d& left_shoulder,
                          const Eigen::Vector3d& right_shoulder,
                          const Eigen::Vector3d& fall_direction, const Eigen::Vector3d& gravity);

/// §3.2.1's pivot when no contact point is given: the midpoint of the feet projected on the
/// ground plane (orthogonally, i.e. along its normal).
Eigen::Vector3d FeetPivot(const Eigen::Vector3d& left_foot, const Eigen::Vector3d& right_foot,
                          const PlanarSurface& ground);

/// Orthogonal projection of `p` on the plane of `surface`.
Eigen::Vector3d ProjectOnPlane(const PlanarSurface& surface, const Eigen::Vector3d& p);

/// A shoulder's trajectory: the circle the shoulder describes when the stick rotates (§3.2.1),
/// p(θ) = center + radius (cos θ e1 + sin θ e2), θ ≥ 0 in the direction of the fall.
struct ShoulderCircle {
  bool valid = false;  ///< False for an invalid stick or a shoulder on the axis (radius 0).
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< Projection of the shoulder on the axis.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();   ///< The stick's axis.
  double radius = 0.0;                               ///< Distance of the shoulder to the axis.
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitZ();     ///< center → current shoulder, unit.
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitX();     ///< axis × e1: direction of motion at θ = 0.

  Eigen::Vector3d PointAt(double theta) const;
};

/// The circle of one shoulder about the stick's axis (§3.2.1).
ShoulderCircle ShoulderTrajectory(const StickModel& stick, const Eigen::Vector3d& shoulder);

}  // namespace ukemi::landing
