#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "controller/polytopes/polytope.h"
#include "controller/polytopes/polytope_internal.h"

// The torque-limited force polytope {C τ + d : τ in the box} (Eq. 4.6–4.8): a zonotope, built
// directly from its generators, the hull of its corners as the fallback.
namespace ukemi::polytopes {

namespace {

using namespace internal;  // NOLINT(google-build-using-namespace): this module's own helpers.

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

}  // namespace ukemi::polytopes
