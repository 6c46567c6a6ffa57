#include "controller/landing/workspace.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "controller/geometry/hull_mesh.h"

namespace ukemi::landing {

namespace {

struct Plane {
  Eigen::Vector3d n;
  double b;
};

}  // namespace

double Polyhedron::MaxViolation(const Eigen::Vector3d& p) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  return (A * p - b).maxCoeff();
}

bool Polyhedron::Contains(const Eigen::Vector3d& p, double tolerance) const {
  if (empty()) return false;
  if ((p.array() < box_min.array() - tolerance).any() ||
      (p.array() > box_max.array() + tolerance).any()) {
    return false;
  }
  const double* a = A.data();
  for (Eigen::Index k = 0; k < A.rows(); ++k, a += 3) {
    if (a[0] * p.x() + a[1] * p.y() + a[2] * p.z() > b[k] + tolerance) return false;
  }
  return true;
}

bool Polyhedron::ContainsSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b_,
                                 double tolerance) const {
  // Convex set: the segment is inside iff both endpoints are (§3.2.1 selection test).
  return Contains(a, tolerance) && Contains(b_, tolerance);
}

const char* ToString(WorkspaceStatus status) {
  switch (status) {
    case WorkspaceStatus::kOk:
      return "ok";
    case WorkspaceStatus::kTooFewPoints:
      return "fewer than 4 points";
    case WorkspaceStatus::kNonFinite:
      return "non-finite input";
    case WorkspaceStatus::kDegenerate:
      return "points (nearly) coplanar: no volume";
    case WorkspaceStatus::kBadForward:
      return "forward axis is zero";
  }
  return "?";
}

namespace {

// The hull as a Polyhedron, and its edges as pairs of indices into `vertices` when asked.
Polyhedron Hull(const std::vector<Eigen::Vector3d>& points, double relative_tolerance,
                WorkspaceStatus& st, std::vector<std::pair<std::size_t, std::size_t>>* edges) {
  st = WorkspaceStatus::kOk;
  Polyhedron out;
  if (points.size() < 4) {
    st = WorkspaceStatus::kTooFewPoints;
    return out;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    if (!p.allFinite()) {
      st = WorkspaceStatus::kNonFinite;
      return out;
    }
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  // Coplanarity (and collinearity, coincidence): the rms thickness along the points' thinnest
  // principal direction, against their extent. CGAL would return a flat mesh instead.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  double extent = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - mean;
    cov += d * d.transpose();
    extent = std::max(extent, d.norm());
  }
  cov /= static_cast<double>(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov, Eigen::EigenvaluesOnly);
  const double thickness = std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
  if (!(extent > 0.0) || !(thickness > relative_tolerance * extent)) {
    st = WorkspaceStatus::kDegenerate;
    return out;
  }

  // The canonical mesh (vertices in lexicographic order): the polyhedron depends on the points
  // only, not on CGAL's output order.
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "points as one 3 x n matrix");
  const geometry::HullMesh mesh = geometry::ConvexHullMesh(Eigen::Map<const Eigen::Matrix3Xd>(
      points.front().data(), 3, static_cast<Eigen::Index>(points.size())));
  if (mesh.empty()) {
    st = WorkspaceStatus::kDegenerate;
    return out;
  }

  out.vertices.reserve(static_cast<std::size_t>(mesh.vertices.cols()));
  Eigen::Vector3d g = Eigen::Vector3d::Zero();  // Vertex mean: strictly inside.
  for (Eigen::Index i = 0; i < mesh.vertices.cols(); ++i) {
    out.vertices.push_back(mesh.vertices.col(i));
    g += out.vertices.back();
  }
  if (edges) {
    edges->clear();
    for (const auto& [i, j] : mesh.Edges())
      edges->emplace_back(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
  }
  g /= static_cast<double>(out.vertices.size());

  std::vector<Plane> planes;
  planes.reserve(mesh.triangles.size());
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const std::array<int, 3>& t : mesh.triangles) {
    Eigen::Vector3d tri[3] = {mesh.vertices.col(t[0]), mesh.vertices.col(t[1]),
                              mesh.vertices.col(t[2])};
    Eigen::Vector3d n = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
    // Tetrahedron (g, facet) with the facet's orientation made outward.
    if (n.dot(tri[0] - g) < 0.0) {
      n = -n;
      std::swap(tri[1], tri[2]);
    }
    const double vol = (tri[0] - g).dot((tri[1] - g).cross(tri[2] - g)) / 6.0;
    volume += vol;
    moment += vol * (g + tri[0] + tri[1] + tri[2]) / 4.0;
    const double len = n.norm();
    if (!(len > 0.0)) continue;
    n /= len;
    planes.push_back({n, n.dot(tri[0])});
  }
  if (!(volume > std::pow(relative_tolerance * extent, 3)) || planes.size() < 4) {
    st = WorkspaceStatus::kDegenerate;
    return out;
  }
  // Coplanar facets (a triangulated square face) give the same plane: keep one.
  std::sort(planes.begin(), planes.end(), [](const Plane& x, const Plane& y) {
    if (x.n.x() != y.n.x()) return x.n.x() < y.n.x();
    if (x.n.y() != y.n.y()) return x.n.y() < y.n.y();
    if (x.n.z() != y.n.z()) return x.n.z() < y.n.z();
    return x.b < y.b;
  });
  std::vector<Plane> unique;
  const double plane_tol = 1e-9 * std::max(1.0, extent);
  for (const Plane& p : planes) {
    if (!unique.empty() && (unique.back().n - p.n).norm() < 1e-9 &&
        std::abs(unique.back().b - p.b) < plane_tol) {
      continue;
    }
    unique.push_back(p);
  }
  out.A.resize(static_cast<Eigen::Index>(unique.size()), 3);
  out.b.resize(static_cast<Eigen::Index>(unique.size()));
  for (std::size_t i = 0; i < unique.size(); ++i) {
    out.A.row(static_cast<Eigen::Index>(i)) = unique[i].n.transpose();
    out.b[static_cast<Eigen::Index>(i)] = unique[i].b;
  }
  out.volume = volume;
  out.centroid = moment / volume;
  out.box_min = out.box_max = out.vertices[0];
  for (const auto& v : out.vertices) {
    out.box_min = out.box_min.cwiseMin(v);
    out.box_max = out.box_max.cwiseMax(v);
  }
  return out;
}

}  // namespace

Polyhedron ConvexHull(const std::vector<Eigen::Vector3d>& points, WorkspaceStatus* status,
                      double relative_tolerance) {
  WorkspaceStatus local = WorkspaceStatus::kOk;
  return Hull(points, relative_tolerance, status ? *status : local, nullptr);
}

WorkspaceResult BuildArmWorkspace(const std::vector<Eigen::Vector3d>& wrist_points_torso,
                                  const Eigen::Vector3d& forward_torso, double relative_tolerance) {
  WorkspaceResult r;
  if (!forward_torso.allFinite()) {
    r.status = WorkspaceStatus::kNonFinite;
    r.message = "forward axis is not finite";
    return r;
  }
  const double fn = forward_torso.norm();
  if (!(fn > 1e-12)) {
    r.status = WorkspaceStatus::kBadForward;
    r.message = ToString(r.status);
    return r;
  }
  const Eigen::Vector3d forward = forward_torso / fn;
  r.workspace.forward = forward;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  Polyhedron hull = Hull(wrist_points_torso, relative_tolerance, r.status, &edges);
  if (r.status != WorkspaceStatus::kOk) {
    r.message = std::string("arm workspace hull: ") + ToString(r.status) + " (" +
                std::to_string(wrist_points_torso.size()) + " points)";
    return r;
  }

  // Split by the coronal plane forward·p = 0 (§3.2.1): each half is the hull of the hull's
  // vertices on its side plus the section of the hull by the plane (its edges' crossings).
  double extent = 0.0;
  for (const auto& v : hull.vertices) extent = std::max(extent, (v - hull.centroid).norm());
  const double tol = relative_tolerance * std::max(extent, 1e-3);
  std::vector<Eigen::Vector3d> front_pts, back_pts, section;
  std::vector<double> s(hull.vertices.size());
  for (std::size_t i = 0; i < hull.vertices.size(); ++i) {
    s[i] = forward.dot(hull.vertices[i]);
    if (s[i] >= -tol) front_pts.push_back(hull.vertices[i]);
    if (s[i] <= tol) back_pts.push_back(hull.vertices[i]);
  }
  // The section: where the hull's edges cross the plane strictly.
  for (const auto& [i, j] : edges) {
    if ((s[i] > tol && s[j] < -tol) || (s[i] < -tol && s[j] > tol)) {
      const double t = s[i] / (s[i] - s[j]);
      section.push_back(hull.vertices[i] + t * (hull.vertices[j] - hull.vertices[i]));
    }
  }
  front_pts.insert(front_pts.end(), section.begin(), section.end());
  back_pts.insert(back_pts.end(), section.begin(), section.end());
  WorkspaceStatus fs, bs;
  r.workspace.front = ConvexHull(front_pts, &fs, relative_tolerance);
  r.workspace.back = ConvexHull(back_pts, &bs, relative_tolerance);
  r.workspace.hull = std::move(hull);
  if (fs != WorkspaceStatus::kOk) r.message += std::string("front half empty: ") + ToString(fs);
  if (bs != WorkspaceStatus::kOk) {
    if (!r.message.empty()) r.message += "; ";
    r.message += std::string("back half empty: ") + ToString(bs);
  }
  return r;
}

}  // namespace ukemi::landing
