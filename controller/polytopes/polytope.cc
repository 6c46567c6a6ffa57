#include "controller/polytopes/polytope.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "controller/geometry/hull_mesh.h"
#include "controller/geometry/monotone_chain.h"
#include "controller/polytopes/polytope_internal.h"

// Hulls (the canonical CGAL mesh of controller/geometry and the degenerate cases), the
// H-representation, the friction cone. The box image is in zonotope.cc, the intersection in
// intersect.cc.
namespace ukemi::polytopes {

namespace internal {

HRep ToHRep(const std::vector<Row>& rows) {
  HRep out;
  out.G.resize(static_cast<Eigen::Index>(rows.size()), 3);
  out.h.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    out.G.row(static_cast<Eigen::Index>(k)) = rows[k].g.transpose();
    out.h(static_cast<Eigen::Index>(k)) = rows[k].h;
  }
  return out;
}

// The supporting halfspace of the vertices with unit normal g: h = max_j g·v_j, so that every
// vertex satisfies it exactly whatever the rounding of g.
Row Support(const Eigen::Vector3d& g, const Eigen::Matrix3Xd& vertices) {
  return {g, (g.transpose() * vertices).maxCoeff()};
}

// Counter-clockwise order about `axis` of points around their mean (a convex polygon).
std::vector<int> OrderAround(const std::vector<Eigen::Vector3d>& points,
                             const Eigen::Vector3d& axis) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& p : points) m += p;
  m /= static_cast<double>(points.size());
  const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.normalized().cross(u);
  std::vector<double> angle(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d r = points[i] - m;
    angle[i] = std::atan2(r.dot(w), r.dot(u));
  }
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return angle[static_cast<std::size_t>(a)] < angle[static_cast<std::size_t>(b)];
  });
  return order;
}

// The points without near-duplicates (within eps, the first kept): CGAL's hull of two points
// 1e-16 apart has sliver facets whose normals are noise. Sorted on x, then a sweep.
Eigen::Matrix3Xd Unique(const Eigen::Matrix3Xd& pts, double eps) {
  std::vector<int> order(static_cast<std::size_t>(pts.cols()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return pts(0, a) < pts(0, b); });
  std::vector<int> kept;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int a = order[i];
    bool duplicate = false;
    for (std::size_t k = kept.size(); k-- > 0;) {
      const int b = kept[k];
      if (pts(0, a) - pts(0, b) > eps) break;
      if ((pts.col(a) - pts.col(b)).norm() <= eps) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) kept.push_back(a);
  }
  if (kept.size() == order.size()) return pts;
  std::sort(kept.begin(), kept.end());
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t i = 0; i < kept.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) = pts.col(kept[i]);
  return out;
}

// Whether the loops (vertex indices 0..nv−1) close a polyhedral sphere: every directed edge
// once, its reverse once (consistently oriented, two faces per edge), every vertex used, and
// Euler's V − E + F = 2.
bool ClosedSurface(const std::vector<std::vector<int>>& faces, int nv) {
  std::vector<std::pair<int, int>> edges;
  std::vector<char> used(static_cast<std::size_t>(nv), 0);
  for (const auto& f : faces) {
    if (f.size() < 3) return false;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const int a = f[i], b = f[(i + 1) % f.size()];
      if (a < 0 || a >= nv || a == b) return false;
      used[static_cast<std::size_t>(a)] = 1;
      edges.emplace_back(a, b);
    }
  }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
  for (const auto& [a, b] : edges)
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(b, a))) return false;
  if (std::find(used.begin(), used.end(), 0) != used.end()) return false;
  const long e = static_cast<long>(edges.size()) / 2;
  return nv - e + static_cast<long>(faces.size()) == 2;
}

// Lexicographic order of the columns, and the loops renumbered to it: the canonical form.
void SortVertices(Polytope& p) {
  const Eigen::Index nv = p.vertices.cols();
  std::vector<int> order(static_cast<std::size_t>(nv));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const double* x = p.vertices.col(a).data();
    const double* y = p.vertices.col(b).data();
    return std::lexicographical_compare(x, x + 3, y, y + 3);
  });
  std::vector<int> rank(static_cast<std::size_t>(nv));
  Eigen::Matrix3Xd sorted(3, nv);
  for (Eigen::Index i = 0; i < nv; ++i) {
    sorted.col(i) = p.vertices.col(order[static_cast<std::size_t>(i)]);
    rank[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = static_cast<int>(i);
  }
  p.vertices = std::move(sorted);
  for (auto& f : p.faces)
    for (int& i : f) i = rank[static_cast<std::size_t>(i)];
}

}  // namespace internal

namespace {

using namespace internal;  // NOLINT(google-build-using-namespace): this module's own helpers.

Polytope Point(const Eigen::Vector3d& p) {
  Polytope out;
  out.status = PolytopeStatus::kOk;
  out.dimension = 0;
  out.vertices = p;
  std::vector<Row> rows;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
    rows.push_back({e, p(i)});
    rows.push_back({-e, -p(i)});
  }
  out.H = ToHRep(rows);
  out.faces = {{0}};
  return out;
}

// The segment of the points' extreme projections on u; (w1, w2) completes an orthonormal basis.
Polytope Segment(const Eigen::Matrix3Xd& pts, const Eigen::Vector3d& m, const Eigen::Vector3d& u,
                 const Eigen::Vector3d& w1, const Eigen::Vector3d& w2) {
  const Eigen::VectorXd t = u.transpose() * (pts.colwise() - m);
  Eigen::Index lo = 0, hi = 0;
  t.minCoeff(&lo);
  t.maxCoeff(&hi);
  Polytope out;
  out.status = PolytopeStatus::kOk;
  out.dimension = 1;
  out.vertices.resize(3, 2);
  out.vertices.col(0) = pts.col(lo);
  out.vertices.col(1) = pts.col(hi);
  std::vector<Row> rows;
  for (const Eigen::Vector3d& g : {u, w1, w2}) {
    rows.push_back(Support(g, out.vertices));
    rows.push_back(Support(-g, out.vertices));
  }
  out.H = ToHRep(rows);
  out.faces = {{0, 1}};
  return out;
}

// The polygon of the points in the plane through m spanned by (u, w): Andrew's monotone chain
// on the projections, counter-clockwise about u × w. Falls back to a segment when (numerically)
// collinear.
Polytope Polygon(const Eigen::Matrix3Xd& pts, const Eigen::Vector3d& m, const Eigen::Vector3d& u,
                 const Eigen::Vector3d& w, double extent, double tol) {
  const Eigen::Vector3d nrm = u.cross(w);
  const Eigen::Index n = pts.cols();
  std::vector<Eigen::Vector2d> xy(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d r = pts.col(i) - m;
    xy[static_cast<std::size_t>(i)] = {r.dot(u), r.dot(w)};
  }
  const std::vector<int> hull = geometry::MonotoneChain(xy, tol * extent * extent, 0.0);
  if (hull.size() < 3) return Segment(pts, m, u, w, nrm);

  Polytope out;
  out.status = PolytopeStatus::kOk;
  out.dimension = 2;
  out.vertices.resize(3, static_cast<Eigen::Index>(hull.size()));
  for (std::size_t i = 0; i < hull.size(); ++i)
    out.vertices.col(static_cast<Eigen::Index>(i)) = pts.col(hull[i]);
  std::vector<Row> rows;
  std::vector<int> loop;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector3d e = out.vertices.col(static_cast<Eigen::Index>((i + 1) % hull.size())) -
                              out.vertices.col(static_cast<Eigen::Index>(i));
    rows.push_back(Support(e.cross(nrm).normalized(), out.vertices));
    loop.push_back(static_cast<int>(i));
  }
  rows.push_back(Support(nrm, out.vertices));
  rows.push_back(Support(-nrm, out.vertices));
  out.H = ToHRep(rows);
  out.faces = {loop};
  return out;
}

// The 3-D hull (geometry's canonical CGAL mesh: vertices in lexicographic order, triangles as
// sorted index triples, so that the polytope is the same bit for bit in every call and on every
// thread), its coplanar triangles merged into polygonal facets. Empty when CGAL returns a flat
// mesh.
Polytope Solid(const Eigen::Matrix3Xd& pts, double extent, double tol) {
  geometry::HullMesh mesh = geometry::ConvexHullMesh(pts);
  Polytope out;
  if (mesh.empty()) return out;
  out.vertices = std::move(mesh.vertices);
  int nv = static_cast<int>(out.vertices.cols());
  const Eigen::Vector3d g = out.vertices.rowwise().mean();  // Strictly inside.

  // Groups of triangles in one plane: a triangle joins a group when its normal agrees and its
  // three vertices lie within tol × extent of the group's plane.
  struct Group {
    Eigen::Vector3d n;
    double b;
    std::vector<int> members;
  };
  std::vector<Group> groups;
  const double eps = tol * extent;
  for (const std::array<int, 3>& tri : mesh.triangles) {
    const Eigen::Vector3d a = out.vertices.col(tri[0]), b = out.vertices.col(tri[1]),
                          c = out.vertices.col(tri[2]);
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(n.norm() > 0.0)) continue;
    n.normalize();
    if (n.dot(a - g) < 0.0) n = -n;
    Group* into = nullptr;
    for (Group& gr : groups) {
      if (gr.n.dot(n) > 0.99 && std::abs(gr.n.dot(a) - gr.b) <= eps &&
          std::abs(gr.n.dot(b) - gr.b) <= eps && std::abs(gr.n.dot(c) - gr.b) <= eps) {
        into = &gr;
        break;
      }
    }
    if (!into) {
      groups.push_back({n, n.dot(a), {}});
      into = &groups.back();
    }
    for (int t : tri)
      if (std::find(into->members.begin(), into->members.end(), t) == into->members.end())
        into->members.push_back(t);
  }
  if (groups.size() < 4) return Polytope{};

  std::vector<Row> rows;
  for (const Group& gr : groups) {
    std::vector<Eigen::Vector3d> pts3;
    for (int m : gr.members) pts3.push_back(out.vertices.col(m));
    const std::vector<int> order = OrderAround(pts3, gr.n);
    std::vector<int> loop;
    // Newell's normal of the ordered loop: robust to sliver triangles in the group.
    Eigen::Vector3d newell = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < order.size(); ++i) {
      const Eigen::Vector3d& p = pts3[static_cast<std::size_t>(order[i])];
      const Eigen::Vector3d& q = pts3[static_cast<std::size_t>(order[(i + 1) % order.size()])];
      newell +=
          Eigen::Vector3d((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                          (p.x() - q.x()) * (p.y() + q.y()));
      loop.push_back(gr.members[static_cast<std::size_t>(order[i])]);
    }
    const Eigen::Vector3d n =
        newell.norm() > 0.0 && newell.dot(gr.n) > 0.0 ? newell.normalized() : gr.n;
    const Row row = Support(n, out.vertices);
    // A sliver triangle's normal is noise: its row supports the hull but is no facet (its
    // vertices are off it). Its vertices belong to the neighbouring facets: drop it.
    bool facet = true;
    for (int m : gr.members) facet = facet && row.h - n.dot(out.vertices.col(m)) <= eps;
    if (!facet) continue;
    rows.push_back(row);
    out.faces.push_back(std::move(loop));
  }
  if (rows.size() < 4) return Polytope{};

  // A vertex of a solid is on at least 3 facets. CGAL keeps, as vertices, points that are in
  // exact arithmetic inside an edge or a facet when rounding puts them a hair outside (e.g. the
  // corners of parallel generators of a box image): on 1 or 2 merged facets only, they are not
  // extreme within the tolerance. Drop them (and the facets left with fewer than 3 vertices).
  for (;;) {
    std::vector<int> count(static_cast<std::size_t>(nv), 0);
    for (const auto& f : out.faces)
      for (int i : f) ++count[static_cast<std::size_t>(i)];
    if (std::all_of(count.begin(), count.end(), [](int c) { return c >= 3; })) break;
    std::vector<int> keep(static_cast<std::size_t>(nv), -1);
    int kept = 0;
    for (int i = 0; i < nv; ++i)
      if (count[static_cast<std::size_t>(i)] >= 3) keep[static_cast<std::size_t>(i)] = kept++;
    Eigen::Matrix3Xd vertices(3, kept);
    for (int i = 0; i < nv; ++i)
      if (keep[static_cast<std::size_t>(i)] >= 0)
        vertices.col(keep[static_cast<std::size_t>(i)]) = out.vertices.col(i);
    std::vector<Row> kept_rows;
    std::vector<std::vector<int>> kept_faces;
    for (std::size_t f = 0; f < out.faces.size(); ++f) {
      std::vector<int> loop;
      for (int i : out.faces[f])
        if (keep[static_cast<std::size_t>(i)] >= 0)
          loop.push_back(keep[static_cast<std::size_t>(i)]);
      if (loop.size() < 3) continue;
      kept_rows.push_back(rows[f]);
      kept_faces.push_back(std::move(loop));
    }
    out.vertices = std::move(vertices);
    rows = std::move(kept_rows);
    out.faces = std::move(kept_faces);
    nv = kept;
    if (rows.size() < 4 || nv < 4) return Polytope{};
  }
  out.H = ToHRep(rows);
  out.status = PolytopeStatus::kOk;
  out.dimension = 3;
  return out;
}

}  // namespace

double HRep::MaxViolation(const Eigen::Vector3d& f) const {
  if (G.rows() == 0) return -std::numeric_limits<double>::infinity();
  return (G * f - h).maxCoeff();
}

HRep HRep::Stack(const HRep& a, const HRep& b) {
  HRep out;
  out.G.resize(a.G.rows() + b.G.rows(), 3);
  out.G << a.G, b.G;
  out.h.resize(a.h.size() + b.h.size());
  out.h << a.h, b.h;
  return out;
}

const char* ToString(PolytopeStatus status) {
  switch (status) {
    case PolytopeStatus::kOk:
      return "ok";
    case PolytopeStatus::kEmpty:
      return "empty";
    case PolytopeStatus::kNonFinite:
      return "non-finite input or unbounded torque limits";
  }
  return "?";
}

namespace {

Polytope Hull(const Eigen::Matrix3Xd& points, double relative_tolerance) {
  const Eigen::Vector3d m = points.rowwise().mean();
  const Eigen::Matrix3Xd centered = points.colwise() - m;
  const double extent = centered.colwise().norm().maxCoeff();
  if (!(extent > relative_tolerance * m.norm()) || extent == 0.0) return Point(m);
  const Eigen::Matrix3Xd unique = Unique(points, relative_tolerance * extent);
  if (unique.cols() < points.cols()) return Hull(unique, relative_tolerance);

  // Affine dimension: singular values of the centered points against the largest.
  const Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 3>> svd(centered.transpose(),
                                                                       Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  const Eigen::Matrix3d V = svd.matrixV();
  const int dim =
      1 + (s(1) > relative_tolerance * s(0) ? 1 : 0) + (s(2) > relative_tolerance * s(0) ? 1 : 0);
  if (dim == 3) {
    Polytope solid = Solid(points, extent, relative_tolerance);
    if (solid.ok()) return solid;
  }
  if (dim >= 2) return Polygon(points, m, V.col(0), V.col(1), extent, relative_tolerance);
  return Segment(points, m, V.col(0), V.col(1), V.col(2));
}

}  // namespace

Polytope ConvexHull(const Eigen::Matrix3Xd& points, double relative_tolerance) {
  Polytope out;
  if (points.cols() == 0) return out;
  if (!points.allFinite()) {
    out.status = PolytopeStatus::kNonFinite;
    return out;
  }
  out = Hull(points, relative_tolerance);
  // Every input point inside, exactly: near-duplicates merged, the thickness of a flat set
  // (dimension < 3 within the tolerance) and nearly collinear polygon points dropped are
  // covered by raising the offsets to the max over all the points.
  out.H.h = out.H.h.cwiseMax((out.H.G * points).rowwise().maxCoeff());
  return out;
}

HRep FrictionCone(const Eigen::Vector3d& normal, double friction, int generators) {
  const double len = normal.norm();
  if (!(len > 0.0) || !normal.allFinite()) {
    throw std::invalid_argument("FrictionCone: the surface normal must be finite and non-zero");
  }
  if (!(friction >= 0.0) || !std::isfinite(friction)) {
    throw std::invalid_argument("FrictionCone: friction coefficient " + std::to_string(friction) +
                                " must be finite and >= 0");
  }
  if (generators < 3) {
    throw std::invalid_argument("FrictionCone: " + std::to_string(generators) +
                                " generators; a pyramid needs at least 3");
  }
  const Eigen::Vector3d n = normal / len;
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  const double half = kPi / generators;
  std::vector<Row> rows;
  rows.push_back({-n, 0.0});
  // The face between the edges at θ_k and θ_k+1 = θ_k + 2·half: its outward normal is the
  // mid-direction m minus μ cos(half) n, orthogonal to both edges n + μ(cos(φ ± half) ...).
  for (int k = 0; k < generators; ++k) {
    const double phi = (2 * k + 1) * half;
    const Eigen::Vector3d m = std::cos(phi) * t1 + std::sin(phi) * t2;
    rows.push_back({(m - friction * std::cos(half) * n).normalized(), 0.0});
  }
  return ToHRep(rows);
}

}  // namespace ukemi::polytopes
