#pragma once
// Arm-workspace polyhedra (thesis §3.2.1): "the arms' workspaces define two polyhedra which are
// split in two by the coronal plane, leading to one polyhedron for reachable Front Fall points
// and one for reachable Back Fall points. We then compute the centroid of each polyhedron.
// Note that these are calculated off-line only once and are associated with the geometric
// model of the robot."
//
// Here, for one arm: the convex hull of sampled reachable wrist positions given in the torso
// frame (geometry::ConvexHullMesh: CGAL's hull in canonical order), stored as an H-representation
// A p ≤ b (one row per hull facet, unit outward normals) plus its vertices, then split by the
// coronal plane {p : forward·p = 0} (through the torso origin): the front part is the hull of
// the sampled points with forward·p ≥ 0 plus the points where the hull's edges cross the plane
// (its section by the plane), the back part likewise. Since the vertices of hull ∩ half-space
// are exactly the hull's vertices in the half-space and its edges' crossings of the plane, this
// is the exact clipped polyhedron. Centroids are volume centroids.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace ukemi::landing {

/// A convex polyhedron: {p : A p ≤ b}, with its vertices and volume centroid (frame of the
/// points it was built from). Empty (no rows) when it could not be built.
struct Polyhedron {
  /// Unit outward facet normals, one per row (row-major: a row is contiguous).
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> A;
  Eigen::VectorXd b;                                   ///< Facet offsets.
  std::vector<Eigen::Vector3d> vertices;               ///< Hull vertices.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< Volume centroid.
  double volume = 0.0;                                 ///< [m³].
  /// Axis-aligned bounds of the vertices: a cheap rejection before A p ≤ b. ±inf (no
  /// rejection) for a hand-built polyhedron.
  Eigen::Vector3d box_min = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector3d box_max = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());

  bool empty() const { return A.rows() == 0; }
  /// max_k (A_k p − b_k): ≤ 0 inside, the distance outside of the farthest facet plane.
  double MaxViolation(const Eigen::Vector3d& p) const;
  /// Point in polyhedron, A p ≤ b + tolerance. An empty polyhedron contains nothing.
  bool Contains(const Eigen::Vector3d& p, double tolerance = 1e-9) const;
  /// Segment in polyhedron: for a convex set, both endpoints inside.
  bool ContainsSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       double tolerance = 1e-9) const;
};

/// One arm's reachable workspace, in the torso frame.
struct ArmWorkspace {
  Polyhedron hull;   ///< The whole convex hull.
  Polyhedron front;  ///< hull ∩ {forward·p ≥ 0}: reachable Front Fall points.
  Polyhedron back;   ///< hull ∩ {forward·p ≤ 0}: reachable Back Fall points.
  Eigen::Vector3d forward = Eigen::Vector3d::UnitX();  ///< Unit normal of the coronal plane.
};

enum class WorkspaceStatus {
  kOk,            ///< Hull built; `front` or `back` may still be empty (see the message).
  kTooFewPoints,  ///< Fewer than 4 points.
  kNonFinite,     ///< A point or the forward axis has a NaN/inf.
  kDegenerate,    ///< All points (nearly) coplanar: no volume.
  kBadForward,    ///< The forward axis is (near) zero.
};
const char* ToString(WorkspaceStatus status);

struct WorkspaceResult {
  WorkspaceStatus status = WorkspaceStatus::kOk;
  std::string message;  ///< Why, when not kOk or when a half is empty.
  ArmWorkspace workspace;
  bool ok() const { return status == WorkspaceStatus::kOk; }
};

/// Convex hull of arbitrary points (≥ 4, not coplanar; `status` says otherwise), as above.
/// `relative_tolerance` × the points' extent is the coplanarity threshold.
Polyhedron ConvexHull(const std::vector<Eigen::Vector3d>& points, WorkspaceStatus* status,
                      double relative_tolerance = 1e-9);

/// Builds one arm's workspace polyhedra from sampled wrist positions in the torso frame and the
/// torso's forward axis (the coronal plane's normal, torso frame; need not be unit). Computed
/// once per robot (§3.2.1). Never throws on bad input: returns a status.
WorkspaceResult BuildArmWorkspace(const std::vector<Eigen::Vector3d>& wrist_points_torso,
                                  const Eigen::Vector3d& forward_torso = Eigen::Vector3d::UnitX(),
                                  double relative_tolerance = 1e-9);

}  // namespace ukemi::landing
