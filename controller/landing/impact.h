#pragma once
// Most probable and best impact points (thesis §3.2.1, Fig. 3.2).
//
// MPIP: "all the intersections between shoulders' trajectories and the planes of the surfaces";
// BIP: "for each MPIP its closest point belonging to its respective environment surface. [...]
// the BIP are never on the edge of the surface, we add a safe distance (few centimeters) to the
// edge". Also the small 2-D polygon helpers they use, public for tests and other stages.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "controller/landing/stick.h"
#include "controller/landing/surface.h"

namespace ukemi::landing {

/// Default safe distance of a BIP to the edges of its surface [m] (§3.2.1: "few centimeters").
inline constexpr double kDefaultEdgeMargin = 0.05;

/// One intersection of a shoulder circle with a surface's plane.
struct Mpip {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< World [m], on the plane.
  double angle = 0.0;  ///< Rotation from the current shoulder to it [rad], in [0, π).
};

/// §3.2.1 MPIP: the first point, moving from the shoulder's current point in the direction of
/// the fall (θ increasing) by less than a half turn, where the circle meets the plane of
/// `surface`. Only when the shoulder is strictly on the normal side of the plane (signed
/// distance > 0; a shoulder on the plane is already in contact); nullopt when the circle does
/// not reach the plane within [0, π) (a tangent circle counts: it touches). The polygon is
/// ignored: the MPIP may lie off the surface (Fig. 3.2).
std::optional<Mpip> FindMpip(const ShoulderCircle& circle, const PlanarSurface& surface);

/// §3.2.1 BIP: the point of `surface`'s polygon shrunk by `edge_margin` closest to `mpip`
/// (a point of the plane; off-plane points are projected first). Polygon too small for the
/// margin → its centroid (area centroid; vertex mean for a degenerate polygon). Unbounded
/// surface (empty polygon) → the projection of `mpip` on the plane. Polygons given clockwise
/// are accepted too.
Eigen::Vector3d BestImpactPoint(const PlanarSurface& surface, const Eigen::Vector3d& mpip,
                                double edge_margin = kDefaultEdgeMargin);

/// The BIP's domain on `surface`, (u, v) coordinates: its polygon shrunk by `edge_margin`; a
/// single point (the centroid) when nothing is left or the polygon has < 3 vertices; empty for
/// an unbounded surface. Depends on the surface only: compute it once for static surfaces.
std::vector<Eigen::Vector2d> SafePolygon(const PlanarSurface& surface,
                                         double edge_margin = kDefaultEdgeMargin);

/// BestImpactPoint with the surface's SafePolygon already computed.
Eigen::Vector3d BestImpactPointInSafePolygon(const PlanarSurface& surface,
                                             const std::vector<Eigen::Vector2d>& safe_polygon,
                                             const Eigen::Vector3d& mpip);

// ---- 2-D convex polygon helpers, (u, v) coordinates ----

/// Twice the signed area (> 0 counter-clockwise).
double SignedArea2(const std::vector<Eigen::Vector2d>& polygon);
/// Area centroid; the vertex mean when the area is (near) zero. Empty polygon → (0, 0).
Eigen::Vector2d PolygonCentroid(const std::vector<Eigen::Vector2d>& polygon);
/// The convex polygon shrunk by `margin` (the intersection of its edges' half-planes moved
/// inward by `margin`), counter-clockwise. Empty when nothing is left.
std::vector<Eigen::Vector2d> ShrinkConvexPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                                 double margin);
/// Closest point of a convex polygon (either orientation; a segment or a point also work).
Eigen::Vector2d ClosestPointInConvexPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                            const Eigen::Vector2d& p);

}  // namespace ukemi::landing
