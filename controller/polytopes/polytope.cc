#include "controller/polytopes/polytope.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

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

namespace ukemi::polytopes {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point3>;
using Loop = std::vector<Eigen::Vector3d>;

constexpr double kPi = 3.14159265358979323846;

// One halfspace g·f ≤ h, g unit.
struct Row {
  Eigen::Vector3d g;
  double h;
};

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
  std::vector<int> idx(static_cast<std::size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  const auto at = [&](int i) -> const Eigen::Vector2d& { return xy[static_cast<std::size_t>(i)]; };
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return at(a).x() < at(b).x() || (at(a).x() == at(b).x() && at(a).y() < at(b).y());
  });
  const double area_tol = tol * extent * extent;
  const auto cross = [&](int o, int a, int b) {
    const Eigen::Vector2d oa = at(a) - at(o), ob = at(b) - at(o);
    return oa.x() * ob.y() - oa.y() * ob.x();
  };
  std::vector<int> hull(2 * idx.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], idx[i]) <= area_tol) --k;
    hull[k++] = idx[i];
  }
  for (std::size_t i = idx.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], idx[i]) <= area_tol) --k;
    hull[k++] = idx[i];
  }
  hull.resize(k > 0 ? k - 1 : 0);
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

// The 3-D hull (CGAL), its coplanar triangles merged into polygonal facets. Empty when CGAL
// returns a flat mesh.
Polytope Solid(const Eigen::Matrix3Xd& pts, double extent, double tol) {
  std::vector<Point3> cgal_points;
  cgal_points.reserve(static_cast<std::size_t>(pts.cols()));
  for (Eigen::Index i = 0; i < pts.cols(); ++i)
    cgal_points.emplace_back(pts(0, i), pts(1, i), pts(2, i));
  Mesh mesh;
  CGAL::convex_hull_3(cgal_points.begin(), cgal_points.end(), mesh);
  Polytope out;
  if (mesh.number_of_faces() < 4) return out;

  // convex_hull_3's output order varies from call to call on the same input (measured: the same
  // 128 points give two vertex orders in five calls). Everything below is made to depend on the
  // geometry only: vertices sorted lexicographically, triangles as sorted index triples. The
  // polytope is then the same bit for bit in every call and on every thread.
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
  const Eigen::Vector3d g = out.vertices.rowwise().mean();  // Strictly inside.
  std::vector<std::array<int, 3>> triangles;
  for (const auto f : mesh.faces()) {
    std::array<int, 3> tri{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) tri[static_cast<std::size_t>(k)] = index[static_cast<std::size_t>(v)];
      ++k;
    }
    if (k != 3) continue;  // convex_hull_3 triangulates; be safe anyway.
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    triangles.push_back(tri);
  }
  std::sort(triangles.begin(), triangles.end());

  // Groups of triangles in one plane: a triangle joins a group when its normal agrees and its
  // three vertices lie within tol × extent of the group's plane.
  struct Group {
    Eigen::Vector3d n;
    double b;
    std::vector<int> members;
  };
  std::vector<Group> groups;
  const double eps = tol * extent;
  for (const std::array<int, 3>& tri : triangles) {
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

// Candidate vertices of the zonotope {C τ + d : τ in the box} (Eq. 4.6–4.7), far fewer than
// the 2ⁿ corners: a vertex is the support point of an open cell of the arrangement of planes
// {u : g_k·u = 0} (g_k = C_k (hi_k − lo_k)/2), and every cell has a corner u = ±g_i × g_j. So
// for each pair, the corner with τ_k at the bound of sign(g_k·u), both bounds for the g_k with
// g_k·u ≈ 0 (i, j and any coplanar or null generator), and its reflection through the center.
// A superset of the vertices: the hull prunes the rest. Empty when not worth it (rank < 3, or
// more than 10 generators in one plane): the caller then takes all corners. Besides the count,
// this spares CGAL the near-degenerate interior corners that send it to exact arithmetic.
Eigen::Matrix3Xd ZonotopeCandidates(const Eigen::Matrix3Xd& C, const Eigen::Vector3d& d,
                                    const Eigen::VectorXd& tau_lo, const Eigen::VectorXd& tau_hi,
                                    double tol) {
  const Eigen::Index n = C.cols();
  if (n < 3) return {};
  const Eigen::Matrix3Xd g = C * (0.5 * (tau_hi - tau_lo)).asDiagonal();
  const Eigen::Vector3d center = C * (0.5 * (tau_hi + tau_lo)) + d;
  const double gmax = g.colwise().norm().maxCoeff();
  if (!(gmax > 0.0)) return {};
  std::vector<Eigen::Vector3d> out;
  std::vector<Eigen::Index> zero;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      Eigen::Vector3d u = g.col(i).cross(g.col(j));
      if (!(u.norm() > tol * gmax * gmax)) continue;
      u.normalize();
      Eigen::Vector3d base = center;
      zero.clear();
      for (Eigen::Index k = 0; k < n; ++k) {
        const double s = g.col(k).dot(u);
        if (std::abs(s) <= tol * gmax) {
          zero.push_back(k);
        } else {
          base += s > 0.0 ? g.col(k) : Eigen::Vector3d(-g.col(k));
        }
      }
      if (static_cast<Eigen::Index>(zero.size()) == n || zero.size() > 10) return {};
      for (int mask = 0; mask < (1 << zero.size()); ++mask) {
        Eigen::Vector3d p = base;
        for (std::size_t z = 0; z < zero.size(); ++z)
          p += ((mask >> z) & 1) ? g.col(zero[z]) : Eigen::Vector3d(-g.col(zero[z]));
        out.push_back(p);
        out.push_back(2.0 * center - p);
      }
    }
  }
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(out.size()));
  for (std::size_t i = 0; i < out.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = out[i];
  return m;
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

// The zonotope {C τ + d : τ in the box} (Eq. 4.6–4.8) of rank 3 in closed form, no hull. With
// the generators g_k = C_k (hi_k − lo_k)/2 (null ones dropped, parallel ones summed into one
// direction) and the center c = C (hi + lo)/2 + d:
//   - facets: every plane spanned by two directions (with all the directions in it, within the
//     tolerance) gives the two facets of normal ±n; the facet of n is the zonogon of the in-plane
//     directions around c + Σ_{k out} sign(n·g_k) g_k, and h = n·c + Σ_k |n·g_k| (Eq. A.2);
//   - its loop: the in-plane directions, oriented to angles in [0, π) about n and sorted, are
//     flipped from −1 to +1 then back, one edge each: counter-clockwise seen from outside;
//   - vertices (Eq. A.1): the sign vectors met on the loops, each the corner c + Σ_k s_k g_k.
// O(n³), exact up to the rounding of the sums. Empty (the caller falls back to the hull) when not
// applicable: rank < 3 by ConvexHull's test, or the tolerance makes the planes inconsistent
// (a pair of directions in two planes, or loops not closing a polyhedral sphere).
Polytope DirectZonotope(const Eigen::Matrix3Xd& C, const Eigen::Vector3d& d,
                        const Eigen::VectorXd& tau_lo, const Eigen::VectorXd& tau_hi, double tol) {
  const Eigen::Index n = C.cols();
  if (n < 3 || n > 31) return {};
  const Eigen::Matrix3Xd g = C * (0.5 * (tau_hi - tau_lo)).asDiagonal();
  const Eigen::Vector3d center = C * (0.5 * (tau_hi + tau_lo)) + d;
  const Eigen::VectorXd len = g.colwise().norm().transpose();
  const double gmax = len.maxCoeff();
  if (!(gmax > 0.0) || !std::isfinite(len.sum()) || !center.allFinite()) return {};
  // Rank 3 by ConvexHull's test on the corners: their centered second moment is 2ⁿ g gᵀ, so the
  // singular-value ratios are those of g.
  const Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 3>> svd(g.transpose());
  const Eigen::Vector3d sv = svd.singularValues();
  if (!(sv(2) > tol * sv(0))) return {};

  // Directions: generator k joins direction j (with orientation ±1) when parallel to it.
  std::vector<Eigen::Vector3d> dir, unit;
  std::vector<int> group(static_cast<std::size_t>(n), -1);
  std::vector<double> orient(static_cast<std::size_t>(n), 1.0);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    if (!(len(k) > tol * gmax)) continue;  // Null: τ_k at its upper bound in every vertex.
    std::size_t j = 0;
    while (j < unit.size() && unit[j].cross(g.col(k)).norm() > tol * len(k)) ++j;
    if (j == unit.size()) {
      dir.push_back(Eigen::Vector3d::Zero());
      unit.push_back(g.col(k) / len(k));
    }
    orient[uk] = unit[j].dot(g.col(k)) >= 0.0 ? 1.0 : -1.0;
    dir[j] += orient[uk] * g.col(k);
    group[uk] = static_cast<int>(j);
  }
  const int m = static_cast<int>(dir.size());
  if (m < 3) return {};
  std::vector<double> dlen(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j)
    dlen[static_cast<std::size_t>(j)] = dir[static_cast<std::size_t>(j)].norm();

  // Planes of directions: each pair of directions in exactly one.
  struct Plane {
    Eigen::Vector3d n;
    std::vector<int> members;
  };
  std::vector<Plane> planes;
  std::vector<char> covered(static_cast<std::size_t>(m * m), 0);
  const auto at = [&](int a, int b) -> char& {
    return covered[static_cast<std::size_t>(a * m + b)];
  };
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      if (at(i, j)) continue;
      Eigen::Vector3d nrm =
          dir[static_cast<std::size_t>(i)].cross(dir[static_cast<std::size_t>(j)]);
      const double nn = nrm.norm();
      if (!(nn > 0.0)) return {};
      nrm /= nn;
      Plane plane{nrm, {}};
      for (int k = 0; k < m; ++k) {
        if (k == i || k == j ||
            std::abs(nrm.dot(dir[static_cast<std::size_t>(k)])) <=
                tol * dlen[static_cast<std::size_t>(k)])
          plane.members.push_back(k);
      }
      for (std::size_t a = 0; a < plane.members.size(); ++a)
        for (std::size_t b = a + 1; b < plane.members.size(); ++b) {
          char& c = at(plane.members[a], plane.members[b]);
          if (c) return {};  // Inconsistent within the tolerance.
          c = 1;
        }
      planes.push_back(std::move(plane));
    }
  }

  // Facet loops as sign vectors (bit k set: direction k at +1).
  std::vector<std::vector<std::uint32_t>> loops;
  std::vector<Eigen::Vector3d> normals;
  std::vector<char> in_plane(static_cast<std::size_t>(m));
  std::vector<std::pair<double, int>> angle;
  for (const Plane& plane : planes) {
    for (const double sigma : {1.0, -1.0}) {
      const Eigen::Vector3d N = sigma * plane.n;
      std::fill(in_plane.begin(), in_plane.end(), 0);
      for (int k : plane.members) in_plane[static_cast<std::size_t>(k)] = 1;
      std::uint32_t mask = 0;
      for (int k = 0; k < m; ++k)
        if (!in_plane[static_cast<std::size_t>(k)] && N.dot(dir[static_cast<std::size_t>(k)]) > 0.0)
          mask |= std::uint32_t{1} << k;
      const Eigen::Vector3d e1 = dir[static_cast<std::size_t>(plane.members[0])].normalized();
      const Eigen::Vector3d e2 = N.cross(e1);
      angle.clear();
      for (int k : plane.members) {
        const Eigen::Vector3d& v = dir[static_cast<std::size_t>(k)];
        double th = std::atan2(v.dot(e2), v.dot(e1));
        double ok = 1.0;
        if (th < 0.0) {
          th += kPi;
          ok = -ok;
        }
        if (th >= kPi) {
          th -= kPi;
          ok = -ok;
        }
        angle.emplace_back(th, k);
        if (ok > 0.0) continue;  // Start at oriented −1: actual sign −ok.
        mask |= std::uint32_t{1} << k;
      }
      std::sort(angle.begin(), angle.end());
      std::vector<std::uint32_t> loop;
      loop.push_back(mask);
      for (const auto& [th, k] : angle) {
        mask ^= std::uint32_t{1} << k;
        loop.push_back(mask);
      }
      for (std::size_t t = 0; t + 1 < angle.size(); ++t) {
        mask ^= std::uint32_t{1} << angle[t].second;
        loop.push_back(mask);
      }
      loops.push_back(std::move(loop));
      normals.push_back(N);
    }
  }

  // Vertices: the distinct sign vectors, as corners.
  std::vector<std::uint32_t> masks;
  for (const auto& loop : loops) masks.insert(masks.end(), loop.begin(), loop.end());
  std::sort(masks.begin(), masks.end());
  masks.erase(std::unique(masks.begin(), masks.end()), masks.end());
  Polytope out;
  const auto nv = static_cast<Eigen::Index>(masks.size());
  out.vertices.resize(3, nv);
  for (Eigen::Index v = 0; v < nv; ++v) {
    Eigen::Vector3d p = center;
    for (Eigen::Index k = 0; k < n; ++k) {
      const int j = group[static_cast<std::size_t>(k)];
      const bool plus = j < 0 || ((masks[static_cast<std::size_t>(v)] >> j) & 1u);
      if (plus == (orient[static_cast<std::size_t>(k)] > 0.0)) {
        p += g.col(k);
      } else {
        p -= g.col(k);
      }
    }
    out.vertices.col(v) = p;
  }
  for (const auto& loop : loops) {
    std::vector<int> face;
    for (std::uint32_t s : loop)
      face.push_back(
          static_cast<int>(std::lower_bound(masks.begin(), masks.end(), s) - masks.begin()));
    out.faces.push_back(std::move(face));
  }
  if (!ClosedSurface(out.faces, static_cast<int>(nv))) return {};

  // Rows: the support value, raised to the vertices' max (every vertex inside exactly).
  const double eps = tol * std::max(len.sum(), center.norm());
  std::vector<Row> rows;
  for (std::size_t f = 0; f < normals.size(); ++f) {
    const Eigen::Vector3d& N = normals[f];
    const double h = std::max(N.dot(center) + (N.transpose() * g).cwiseAbs().sum(),
                              (N.transpose() * out.vertices).maxCoeff());
    for (int i : out.faces[f])
      if (!(h - N.dot(out.vertices.col(i)) <= eps)) return {};
    rows.push_back({N, h});
  }
  out.H = ToHRep(rows);
  SortVertices(out);
  out.status = PolytopeStatus::kOk;
  out.dimension = 3;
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

// Bad API arguments of the box: sizes, count, tau_lo > tau_hi (NaN bounds pass: a status).
void CheckBox(const Eigen::Matrix3Xd& C, const Eigen::VectorXd& tau_lo,
              const Eigen::VectorXd& tau_hi, const std::string& who) {
  const Eigen::Index n = C.cols();
  if (tau_lo.size() != n || tau_hi.size() != n) {
    throw std::invalid_argument(who + ": wrong torque-bound size: expected " + std::to_string(n) +
                                " (columns of C), got " + std::to_string(tau_lo.size()) + " and " +
                                std::to_string(tau_hi.size()));
  }
  if (n > 20) {
    throw std::invalid_argument(who + ": " + std::to_string(n) +
                                " joints give 2^n corners; at most 20 are supported");
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    if (tau_lo(j) > tau_hi(j)) {
      throw std::invalid_argument(who + ": tau_lo(" + std::to_string(j) +
                                  ") = " + std::to_string(tau_lo(j)) + " > tau_hi(" +
                                  std::to_string(j) + ") = " + std::to_string(tau_hi(j)));
    }
  }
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

Eigen::Matrix3Xd BoxImageCorners(const Eigen::Matrix3Xd& C, const Eigen::Vector3d& d,
                                 const Eigen::VectorXd& tau_lo, const Eigen::VectorXd& tau_hi) {
  CheckBox(C, tau_lo, tau_hi, "BoxImageCorners");
  // Corner k (bit j set: τ_j at its upper bound) = corner k without its lowest set bit + the
  // j-th column's span: one vector addition per corner.
  const Eigen::Index count = Eigen::Index{1} << C.cols();
  Eigen::Matrix3Xd out(3, count);
  out.col(0) = C * tau_lo + d;
  for (Eigen::Index k = 1; k < count; ++k) {
    Eigen::Index j = 0;
    while (!((k >> j) & 1)) ++j;
    out.col(k) = out.col(k & (k - 1)) + C.col(j) * (tau_hi(j) - tau_lo(j));
  }
  return out;
}

Polytope BoxImage(const Eigen::Matrix3Xd& C, const Eigen::Vector3d& d,
                  const Eigen::VectorXd& tau_lo, const Eigen::VectorXd& tau_hi,
                  double relative_tolerance) {
  CheckBox(C, tau_lo, tau_hi, "BoxImage");
  if (!C.allFinite() || !d.allFinite() || !tau_lo.allFinite() || !tau_hi.allFinite()) {
    Polytope out;
    out.status = PolytopeStatus::kNonFinite;
    return out;
  }
  // Rank 3: the closed form (no hull); otherwise, or if it declines, the hull of the corners.
  Polytope direct = DirectZonotope(C, d, tau_lo, tau_hi, relative_tolerance);
  if (direct.ok()) return direct;
  const Eigen::Matrix3Xd candidates = ZonotopeCandidates(C, d, tau_lo, tau_hi, relative_tolerance);
  if (candidates.cols() > 0) return ConvexHull(candidates, relative_tolerance);
  return ConvexHull(BoxImageCorners(C, d, tau_lo, tau_hi), relative_tolerance);
}

Polytope ZonotopeBoxImage(const Eigen::Matrix3Xd& C, const Eigen::Vector3d& d,
                          const Eigen::VectorXd& tau_lo, const Eigen::VectorXd& tau_hi,
                          double relative_tolerance) {
  CheckBox(C, tau_lo, tau_hi, "ZonotopeBoxImage");
  if (!C.allFinite() || !d.allFinite() || !tau_lo.allFinite() || !tau_hi.allFinite()) {
    Polytope out;
    out.status = PolytopeStatus::kNonFinite;
    return out;
  }
  return DirectZonotope(C, d, tau_lo, tau_hi, relative_tolerance);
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
