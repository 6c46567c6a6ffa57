#include "controller/landing/impact.h"

#include <algorithm>
#include <cmath>

#include "controller/geometry/segment.h"

namespace ukemi::landing {

namespace {

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::optional<Mpip> FindMpip(const ShoulderCircle& circle, const PlanarSurface& surface) {
  if (!circle.valid) return std::nullopt;
  // Signed distance of p(θ) to the plane: s(θ) = k + A cos θ + B sin θ (§3.2.1, MPIP).
  const double k = surface.SignedDistance(circle.center);
  const double a = circle.radius * surface.normal.dot(circle.e1);
  const double b = circle.radius * surface.normal.dot(circle.e2);
  if (!(k + a > 0.0)) return std::nullopt;  // Shoulder not strictly on the normal side.
  const double r2 = a * a + b * b;
  if (!(r2 > 1e-24)) return std::nullopt;  // Circle parallel to the plane.
  // Roots: (cos θ, sin θ) = w with (a, b)·w = −k, |w| = 1, i.e.
  // w± = (−k (a, b) ± sqrt(r² − k²) (−b, a)) / r²; none when |k| > r (plane out of reach).
  const double d2 = r2 - k * k;
  if (d2 < -1e-12 * r2) return std::nullopt;
  const double disc = std::sqrt(std::max(0.0, d2));
  Eigen::Vector2d best;
  bool any = false;
  for (const double sign : {1.0, -1.0}) {
    const Eigen::Vector2d w =
        Eigen::Vector2d(-k * a - sign * disc * b, -k * b + sign * disc * a) / r2;
    // θ ∈ [0, π) ⇔ sin θ > 0, or θ = 0; there, a smaller θ has a larger cos θ.
    if (!(w.y() > 0.0 || (w.y() == 0.0 && w.x() > 0.0))) continue;
    if (!any || w.x() > best.x()) best = w;
    any = true;
  }
  if (!any) return std::nullopt;  // The first root is a half turn or more away.
  const double theta = std::atan2(best.y(), best.x());
  Mpip m;
  m.angle = theta;
  m.point = ProjectOnPlane(
      surface, circle.center + circle.radius * (best.x() * circle.e1 + best.y() * circle.e2));
  return m;
}

double SignedArea2(const std::vector<Eigen::Vector2d>& polygon) {
  double a = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) a += Cross2(polygon[i], polygon[(i + 1) % n]);
  return a;
}

Eigen::Vector2d PolygonCentroid(const std::vector<Eigen::Vector2d>& polygon) {
  if (polygon.empty()) return Eigen::Vector2d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : polygon) mean += p;
  mean /= static_cast<double>(polygon.size());
  // Area centroid about the vertex mean (better conditioned far from the origin).
  double a2 = 0.0;
  Eigen::Vector2d acc = Eigen::Vector2d::Zero();
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d p = polygon[i] - mean, q = polygon[(i + 1) % n] - mean;
    const double w = Cross2(p, q);
    a2 += w;
    acc += w * (p + q);
  }
  double scale = 0.0;
  for (const auto& p : polygon) scale = std::max(scale, (p - mean).squaredNorm());
  if (!(std::abs(a2) > 1e-12 * scale)) return mean;
  return mean + acc / (3.0 * a2);
}

std::vector<Eigen::Vector2d> ShrinkConvexPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                                 double margin) {
  std::vector<Eigen::Vector2d> ccw = polygon;
  if (SignedArea2(ccw) < 0.0) std::reverse(ccw.begin(), ccw.end());
  if (ccw.size() < 3 || !(margin > 0.0)) return ccw;
  const std::size_t n = ccw.size();
  std::vector<Eigen::Vector2d> out = ccw, next;
  next.reserve(2 * n);
  out.reserve(2 * n);
  // Clip by each edge's half-plane moved inward by the margin (Sutherland–Hodgman).
  for (std::size_t i = 0; i < n && !out.empty(); ++i) {
    const Eigen::Vector2d& a = ccw[i];
    const Eigen::Vector2d e = ccw[(i + 1) % n] - a;
    const double len = e.norm();
    if (!(len > 1e-12)) continue;
    const Eigen::Vector2d inward(-e.y() / len, e.x() / len);
    auto f = [&](const Eigen::Vector2d& x) { return inward.dot(x - a) - margin; };
    next.clear();
    const std::size_t m = out.size();
    for (std::size_t j = 0; j < m; ++j) {
      const Eigen::Vector2d& p = out[j];
      const Eigen::Vector2d& q = out[(j + 1) % m];
      const double fp = f(p), fq = f(q);
      if (fp >= 0.0) next.push_back(p);
      if ((fp > 0.0 && fq < 0.0) || (fp < 0.0 && fq > 0.0)) {
        next.push_back(p + (q - p) * (fp / (fp - fq)));
      }
    }
    out.swap(next);
  }
  return out;
}

Eigen::Vector2d ClosestPointInConvexPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                            const Eigen::Vector2d& p) {
  const std::size_t n = polygon.size();
  if (n == 0) return p;
  if (n == 1) return polygon[0];
  const double area2 = SignedArea2(polygon);
  if (n >= 3 && area2 != 0.0) {
    const double sign = area2 > 0.0 ? 1.0 : -1.0;
    bool inside = true;
    for (std::size_t i = 0; i < n && inside; ++i) {
      const Eigen::Vector2d& a = polygon[i];
      inside = sign * Cross2(polygon[(i + 1) % n] - a, p - a) >= 0.0;
    }
    if (inside) return p;
  }
  Eigen::Vector2d best = polygon[0];
  double best_d2 = (best - p).squaredNorm();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d c = geometry::ClosestPointOnSegment(polygon[i], polygon[(i + 1) % n], p);
    const double d2 = (c - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  return best;
}

std::vector<Eigen::Vector2d> SafePolygon(const PlanarSurface& surface, double edge_margin) {
  if (surface.polygon.empty()) return {};
  if (surface.polygon.size() >= 3) {
    std::vector<Eigen::Vector2d> safe = ShrinkConvexPolygon(surface.polygon, edge_margin);
    if (!safe.empty()) return safe;
  }
  return {PolygonCentroid(surface.polygon)};  // Too small for the margin: its centroid.
}

Eigen::Vector3d BestImpactPointInSafePolygon(const PlanarSurface& surface,
                                             const std::vector<Eigen::Vector2d>& safe_polygon,
                                             const Eigen::Vector3d& mpip) {
  // §3.2.1 BIP: closest point of the surface, kept a margin away from its edges.
  if (safe_polygon.empty()) return ProjectOnPlane(surface, mpip);  // Unbounded.
  return surface.ToWorld(ClosestPointInConvexPolygon(safe_polygon, surface.ToPlane(mpip)));
}

Eigen::Vector3d BestImpactPoint(const PlanarSurface& surface, const Eigen::Vector3d& mpip,
                                double edge_margin) {
  return BestImpactPointInSafePolygon(surface, SafePolygon(surface, edge_margin), mpip);
}

}  // namespace ukemi::landing
