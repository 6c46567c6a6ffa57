#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "controller/polytopes/polytope.h"
#include "controller/polytopes/polytope_internal.h"

// A polytope ∩ halfspaces (the friction cone, Fig. 4.1b): its faces clipped, the result
// assembled from the clipped points (the hull as the fallback).
namespace ukemi::polytopes {

namespace {

using namespace internal;  // NOLINT(google-build-using-namespace): this module's own helpers.

// One Sutherland–Hodgman pass of a loop against g·x ≤ h (inside within eps); points on the
// plane (cut points and vertices within eps) are appended to `cap`.
Loop Clip(const Loop& loop, const Eigen::Vector3d& g, double h, double eps, Loop& cap) {
  Loop out;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& s = loop[(i + n - 1) % n];
    const Eigen::Vector3d& e = loop[i];
    const double ds = g.dot(s) - h, de = g.dot(e) - h;
    const bool s_in = ds <= eps, e_in = de <= eps;
    if (s_in != e_in) {
      const Eigen::Vector3d x = s + (ds / (ds - de)) * (e - s);
      out.push_back(x);
      cap.push_back(x);
    }
    if (e_in) {
      out.push_back(e);
      if (de >= -eps) cap.push_back(e);
    }
  }
  return out;
}

// The solid P ∩ {G f ≤ h} from the points of its clipped face loops `pts` and the candidate
// facet rows (P's facets, then the cuts, unit normals), without a hull: a row is a facet when at
// least 3 of the (deduplicated) points are on its plane within eps (rows with the same point set
// are one facet, e.g. a cut through a facet of P); a point is a vertex when on at least 3 facets
// (fewer: inside an edge or a facet); a facet's loop is its vertices in angular order about its
// outward normal. Empty (the caller falls back to ConvexHull) when the points are flat by
// ConvexHull's test or the facets do not close a polyhedral sphere.
Polytope AssembleClipped(const std::vector<Row>& candidates, const Eigen::Matrix3Xd& pts,
                         double eps, double tol) {
  const Eigen::Vector3d m0 = pts.rowwise().mean();
  const double extent0 = (pts.colwise() - m0).colwise().norm().maxCoeff();
  if (!(extent0 > tol * m0.norm()) || extent0 == 0.0) return {};
  const Eigen::Matrix3Xd u = Unique(pts, tol * extent0);
  const Eigen::Vector3d m = u.rowwise().mean();
  const Eigen::Matrix3Xd centered = u.colwise() - m;
  const double extent = centered.colwise().norm().maxCoeff();
  if (!(extent > tol * m.norm()) || extent == 0.0) return {};
  const Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 3>> svd(centered.transpose());
  const Eigen::Vector3d s = svd.singularValues();
  if (!(s(2) > tol * s(0))) return {};

  const auto nu = static_cast<int>(u.cols());
  std::vector<std::vector<int>> on;  // Points on each facet.
  std::vector<Eigen::Vector3d> normals;
  std::vector<int> count(static_cast<std::size_t>(nu), 0);
  for (const Row& r : candidates) {
    const Eigen::RowVectorXd dist = r.g.transpose() * u;
    std::vector<int> t;
    for (int i = 0; i < nu; ++i)
      if (std::abs(dist(i) - r.h) <= eps) t.push_back(i);
    if (t.size() < 3 || std::find(on.begin(), on.end(), t) != on.end()) continue;
    for (int i : t) ++count[static_cast<std::size_t>(i)];
    on.push_back(std::move(t));
    normals.push_back(r.g);
  }
  if (on.size() < 4) return {};

  std::vector<int> index(static_cast<std::size_t>(nu), -1);
  int nv = 0;
  for (int i = 0; i < nu; ++i)
    if (count[static_cast<std::size_t>(i)] >= 3) index[static_cast<std::size_t>(i)] = nv++;
  Polytope out;
  out.vertices.resize(3, nv);
  for (int i = 0; i < nu; ++i)
    if (index[static_cast<std::size_t>(i)] >= 0)
      out.vertices.col(index[static_cast<std::size_t>(i)]) = u.col(i);
  std::vector<Row> rows;
  std::vector<Eigen::Vector3d> loop_pts;
  std::vector<int> loop_idx;
  for (std::size_t f = 0; f < on.size(); ++f) {
    loop_pts.clear();
    loop_idx.clear();
    for (int i : on[f]) {
      const int v = index[static_cast<std::size_t>(i)];
      if (v < 0) continue;
      loop_pts.push_back(out.vertices.col(v));
      loop_idx.push_back(v);
    }
    if (loop_idx.size() < 3) return {};
    std::vector<int> face;
    for (int i : OrderAround(loop_pts, normals[f]))
      face.push_back(loop_idx[static_cast<std::size_t>(i)]);
    // Every input point inside exactly (as ConvexHull): the support value over all of them.
    const Row row = Support(normals[f], pts);
    for (int v : face)
      if (!(row.h - row.g.dot(out.vertices.col(v)) <= eps)) return {};
    rows.push_back(row);
    out.faces.push_back(std::move(face));
  }
  if (!ClosedSurface(out.faces, nv)) return {};
  out.H = ToHRep(rows);
  SortVertices(out);
  out.status = PolytopeStatus::kOk;
  out.dimension = 3;
  return out;
}

}  // namespace

Polytope Intersect(const Polytope& p, const HRep& halfspaces, double relative_tolerance) {
  if (!p.ok()) {
    Polytope out;
    out.status = p.status;
    return out;
  }
  if (!halfspaces.G.allFinite() || !halfspaces.h.allFinite()) {
    Polytope out;
    out.status = PolytopeStatus::kNonFinite;
    return out;
  }
  if (halfspaces.rows() == 0) return p;
  const Polytope rebuilt =
      p.faces.empty() ? ConvexHull(p.vertices, relative_tolerance) : Polytope{};
  const Polytope& src = p.faces.empty() ? rebuilt : p;
  if (!src.ok()) return src;

  const Eigen::Vector3d m = src.vertices.rowwise().mean();
  const double scale = std::max((src.vertices.colwise() - m).colwise().norm().maxCoeff(),
                                src.vertices.colwise().norm().maxCoeff());
  const double eps = relative_tolerance * scale;
  std::vector<Loop> faces;
  for (const auto& face : src.faces) {
    Loop loop;
    for (int i : face) loop.push_back(src.vertices.col(i));
    faces.push_back(std::move(loop));
  }
  for (int k = 0; k < halfspaces.rows(); ++k) {
    const Eigen::Vector3d g = halfspaces.G.row(k).transpose();
    const double h = halfspaces.h(k);
    // Nothing outside: the plane cuts nothing (its cap would be points already on the loops).
    bool outside = false;
    for (const Loop& loop : faces)
      for (const auto& x : loop) outside = outside || g.dot(x) - h > eps;
    if (!outside) continue;
    std::vector<Loop> kept;
    kept.reserve(faces.size() + 1);
    Loop cap;
    for (Loop& loop : faces) {
      bool in = true, out = true;
      for (const auto& x : loop) {
        const double dx = g.dot(x) - h;
        in = in && dx <= eps;
        out = out && dx > eps;
      }
      if (out) continue;
      if (in) {  // Clip would copy it: keep it, its points on the plane join the cap.
        for (const auto& x : loop)
          if (g.dot(x) - h >= -eps) cap.push_back(x);
        kept.push_back(std::move(loop));
        continue;
      }
      kept.push_back(Clip(loop, g, h, eps, cap));
    }
    // A solid cut by the plane gains a facet: the cap polygon, needed by the next planes.
    if (src.dimension == 3 && cap.size() >= 3 && g.norm() > 0.0) {
      Loop unique;
      for (const auto& x : cap) {
        bool seen = false;
        for (const auto& y : unique) seen = seen || (x - y).norm() <= eps;
        if (!seen) unique.push_back(x);
      }
      Loop ordered;
      for (int i : OrderAround(unique, g)) ordered.push_back(unique[static_cast<std::size_t>(i)]);
      kept.push_back(std::move(ordered));
    }
    faces = std::move(kept);
    if (faces.empty()) return Polytope{};
  }
  std::size_t count = 0;
  for (const Loop& loop : faces) count += loop.size();
  Eigen::Matrix3Xd pts(3, static_cast<Eigen::Index>(count));
  Eigen::Index c = 0;
  for (const Loop& loop : faces)
    for (const auto& x : loop) pts.col(c++) = x;
  if (src.dimension == 3) {
    // The facets are among P's and the cuts' planes: assemble them directly, no hull.
    std::vector<Row> candidates;
    for (int k = 0; k < src.H.rows(); ++k)
      candidates.push_back({src.H.G.row(k).transpose(), src.H.h(k)});
    for (int k = 0; k < halfspaces.rows(); ++k) {
      const Eigen::Vector3d g = halfspaces.G.row(k).transpose();
      const double len = g.norm();
      if (len > 0.0) candidates.push_back({g / len, halfspaces.h(k) / len});
    }
    Polytope direct = AssembleClipped(candidates, pts, eps, relative_tolerance);
    if (direct.ok()) return direct;
  }
  return ConvexHull(pts, relative_tolerance);
}

}  // namespace ukemi::polytopes
