#include "controller/geometry/hull_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cstddef>

namespace ukemi::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point3>;

}  // namespace

std::vector<std::pair<int, int>> HullMesh::Edges() const {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * triangles.size());
  for (const std::array<int, 3>& tri : triangles) {
    for (std::size_t i = 0; i < 3; ++i) {
      const int a = tri[i], b = tri[(i + 1) % 3];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

HullMesh ConvexHullMesh(const Eigen::Ref<const Eigen::Matrix3Xd>& points) {
  std::vector<Point3> cgal_points;
  cgal_points.reserve(static_cast<std::size_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    cgal_points.emplace_back(points(0, i), points(1, i), points(2, i));
  Mesh mesh;
  CGAL::convex_hull_3(cgal_points.begin(), cgal_points.end(), mesh);
  HullMesh out;
  if (mesh.number_of_faces() < 4) return out;

  // Everything below depends on the geometry only, not on CGAL's order: vertices sorted
  // lexicographically, triangles as index triples rotated to their smallest index, sorted.
  std::vector<std::pair<Eigen::Vector3d, std::size_t>> found;
  for (const auto v : mesh.vertices()) {
    const Point3& p = mesh.point(v);
    found.push_back({Eigen::Vector3d(p.x(), p.y(), p.z()), static_cast<std::size_t>(v)});
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.first.data(), a.first.data() + 3, b.first.data(),
                                        b.first.data() + 3);
  });
  std::vector<int> index(mesh.num_vertices(), -1);
  out.vertices.resize(3, static_cast<Eigen::Index>(found.size()));
  int nv = 0;
  for (const auto& [p, v] : found) {
    index[v] = nv;
    out.vertices.col(nv++) = p;
  }
  for (const auto f : mesh.faces()) {
    std::array<int, 3> tri{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) tri[static_cast<std::size_t>(k)] = index[static_cast<std::size_t>(v)];
      ++k;
    }
    if (k != 3) continue;  // convex_hull_3 triangulates; be safe anyway.
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    out.triangles.push_back(tri);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

}  // namespace ukemi::geometry
