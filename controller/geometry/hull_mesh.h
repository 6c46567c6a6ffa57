#pragma once
// The 3-D convex hull of points as a triangle mesh in canonical form: CGAL::convex_hull_3 (kept
// inside hull_mesh.cc), whose output order varies from call to call on the same input (measured:
// the same 128 points give two vertex orders in five calls), renumbered so that the mesh depends
// on the hull's geometry only: the vertices in lexicographic order, each triangle rotated to
// start at its smallest index (its orientation kept), the triangles sorted. The same points in
// any order then give the same mesh bit for bit, in every call and on every thread, as long as
// the hull's triangulation is unique (no four hull vertices coplanar; CGAL's choice of diagonal
// on a coplanar face may depend on the input order). landing/ and polytopes/ build their
// polyhedra from it.
#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

namespace ukemi::geometry {

/// A closed triangulated convex surface: the hull's vertices and its triangles.
struct HullMesh {
  /// The hull's vertices, one per column, in lexicographic order (x, then y, then z).
  Eigen::Matrix3Xd vertices;
  /// Index triples into `vertices`, counter-clockwise seen from outside, each starting at its
  /// smallest index, sorted.
  std::vector<std::array<int, 3>> triangles;

  /// No hull: no triangles (CGAL's hull had fewer than 4 faces: the points are flat).
  bool empty() const { return triangles.empty(); }
  /// The mesh's edges (i, j), i < j, each once, sorted.
  std::vector<std::pair<int, int>> Edges() const;
};

/// The convex hull of the points (one per column) by CGAL::convex_hull_3, in the canonical form
/// above. Empty when CGAL's hull has fewer than 4 faces (fewer than 4 points, or all coplanar).
/// The points must be finite; their flatness within a tolerance is the caller's test.
HullMesh ConvexHullMesh(const Eigen::Ref<const Eigen::Matrix3Xd>& points);

}  // namespace ukemi::geometry
