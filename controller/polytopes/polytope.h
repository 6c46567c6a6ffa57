#pragma once
// Convex polytopes of contact forces in R³ (thesis Appendix A): the V-representation (Eq. A.1,
// vertices) and the H-representation (Eq. A.2, G f ≤ h) of the image of a torque box under the
// affine map f = C τ + d (Eq. 4.6–4.8), a linearized friction cone, and their intersection.
// Pure geometry: no robot. The box image of a rank-3 map is built in closed form (a zonotope:
// facets from pairs of generators, vertices from sign vectors, no hull), and its intersection
// with halfspaces by clipping its faces and assembling the facets from the candidate planes
// directly; CGAL::convex_hull_3 (geometry::ConvexHullMesh, in canonical order) remains for
// ConvexHull itself and as the fallback of both when the tolerance makes the direct construction
// inconsistent. Every output is canonical: the same input gives the same polytope bit for bit in
// every call.
//
// Degenerate polytopes (affine dimension < 3, e.g. a limb at a singular configuration makes C
// rank-deficient) are first-class: the dimension comes from the SVD of the centered points, the
// hull is taken in the affine subspace (polygon, segment, point), and the H-representation
// holds each equality n·f = b as the two opposite halfspaces n·f ≤ b, −n·f ≤ −b.
#include <Eigen/Core>
#include <vector>

namespace ukemi::polytopes {

/// H-representation {f : G f ≤ h} (Eq. A.2, 4.8); each row of G has unit norm.
struct HRep {
  Eigen::Matrix<double, Eigen::Dynamic, 3> G;
  Eigen::VectorXd h;

  int rows() const { return static_cast<int>(G.rows()); }
  /// max_k (G_k f − h_k): ≤ 0 inside; −inf for no rows (all of R³).
  double MaxViolation(const Eigen::Vector3d& f) const;
  /// The rows of `a` then those of `b`.
  static HRep Stack(const HRep& a, const HRep& b);
};

enum class PolytopeStatus {
  kOk,         ///< Non-empty, bounded: `vertices`, `H`, `faces` are filled.
  kEmpty,      ///< No point (e.g. the box image lies outside the friction cone).
  kNonFinite,  ///< An input has a NaN, or a torque bound is infinite (unbounded image).
};
const char* ToString(PolytopeStatus status);

/// A bounded convex polytope in R³ [N for contact forces], as both representations.
struct Polytope {
  PolytopeStatus status = PolytopeStatus::kEmpty;
  Eigen::Matrix3Xd vertices;  ///< V-rep (Eq. A.1): the extreme points only, one per column.
  HRep H;                     ///< Contains every vertex; equalities as opposite halfspace pairs.
  /// Affine dimension 0..3, −1 when not kOk.
  int dimension = -1;
  /// Vertex loops into `vertices`: for dimension 3 one per row of H (counter-clockwise seen
  /// from outside); for dimension 2 the polygon; for 1 the segment {0, 1}; for 0 {0}.
  std::vector<std::vector<int>> faces;

  bool ok() const { return status == PolytopeStatus::kOk; }
  bool empty() const { return status != PolytopeStatus::kOk; }
  int num_vertices() const { return static_cast<int>(vertices.cols()); }
};

/// Tolerance of the dimension test and of the coplanar-facet merge, relative to the extent.
inline constexpr double kDefaultRelativeTolerance = 1e-9;

/// Convex hull of points (one per column; any count ≥ 1): dimension by the SVD of the centered
/// points (singular value > tolerance × the largest), then the 3-D hull (CGAL), the 2-D hull in
/// the points' plane, the segment or the point. Coplanar hull triangles are merged into one
/// facet, and hull vertices on fewer than 3 merged facets (inside an edge or a facet within the
/// tolerance, kept by CGAL when rounding puts them a hair outside) are dropped; vertices sorted
/// lexicographically. Each offset h_k is the max of G_k over all the points, so that every point
/// satisfies G p ≤ h exactly (a set flat within the tolerance gets a slab of its true
/// thickness). Zero columns: kEmpty; a NaN or inf: kNonFinite.
Polytope ConvexHull(const Eigen::Matrix3Xd& points,
                    double relative_tolerance = kDefaultRelativeTolerance);

/// The 2ⁿ corners of the box tau_lo ≤ τ ≤ tau_hi mapped by f = C τ + d (Eq. 4.6–4.7): the
/// V-representation before pruning. C is 3 × n, n ≤ 20. Throws std::invalid_argument on sizes.
Eigen::Matrix3Xd BoxImageCorners(const Eigen::Matrix3Xd& C, const Eigen::Vector3d& d,
                                 const Eigen::VectorXd& tau_lo, const Eigen::VectorXd& tau_hi);

/// The torque-limited force polytope {C τ + d : tau_lo ≤ τ ≤ tau_hi} (Eq. 4.6–4.8). Rank 3:
/// ZonotopeBoxImage, in closed form. Rank < 3 (or if ZonotopeBoxImage declines): ConvexHull of
/// the corners, pruned first to the zonotope's candidate vertices (the corners whose signs a
/// direction ±C_i × C_j can select) when C has rank 3; the flat cases need no CGAL. kNonFinite
/// for a NaN or an infinite bound; throws std::invalid_argument on sizes, n > 20 or
/// tau_lo > tau_hi.
Polytope BoxImage(const Eigen::Matrix3Xd& C, const Eigen::Vector3d& d,
                  const Eigen::VectorXd& tau_lo, const Eigen::VectorXd& tau_hi,
                  double relative_tolerance = kDefaultRelativeTolerance);

/// The box image (Eq. 4.6–4.8) of a rank-3 C in closed form, no hull, O(n³): with the
/// generators g_k = C_k (hi_k − lo_k)/2 (null ones dropped, parallel ones summed), every plane
/// spanned by two of them (with all the generators in it) gives the facets ±n, h = n·c +
/// Σ_k |n·g_k| (c the image of the box's center); a facet is the zonogon of its in-plane
/// generators, its loop walked by angle (counter-clockwise from outside); the vertices
/// (Eq. A.1) are the corners c + Σ_k s_k g_k met on the loops: the extreme points only, in
/// lexicographic order (a generic n-generator zonotope: n² − n + 2 vertices, n(n − 1) facets).
/// Generators parallel or coplanar within the tolerance are treated as exactly so. kEmpty when
/// C has rank < 3 (by ConvexHull's test) or the tolerance makes the planes inconsistent (a pair
/// of generators in two planes, loops not closing a sphere): BoxImage then takes the hull.
/// kNonFinite and throws as BoxImage.
Polytope ZonotopeBoxImage(const Eigen::Matrix3Xd& C, const Eigen::Vector3d& d,
                          const Eigen::VectorXd& tau_lo, const Eigen::VectorXd& tau_hi,
                          double relative_tolerance = kDefaultRelativeTolerance);

/// Linearized friction cone of a force f applied TO the robot by a surface of normal `normal`
/// (toward the robot; need not be unit), friction coefficient `friction` ≥ 0: the pyramid with
/// `generators` ≥ 3 edges n + μ(cos θ_k t₁ + sin θ_k t₂), θ_k = 2πk/N_g (t₁ = n.unitOrthogonal(),
/// t₂ = n × t₁), inscribed in the cone (conservative), as halfspaces through the origin:
/// −n·f ≤ 0, then one row per face.
/// Throws std::invalid_argument on a zero normal, μ < 0 or N_g < 3.
HRep FrictionCone(const Eigen::Vector3d& normal, double friction, int generators);

/// P ∩ {f : G f ≤ h} as a polytope again (vertices for the force distribution, Eq. A.1,
/// 4.17–4.18): P's faces clipped by each halfspace (Sutherland–Hodgman, with the cut's cap
/// polygon added; a plane with nothing outside is skipped). For a solid the result is then
/// assembled without a hull: its facets are the rows of P and the (normalized) halfspaces with
/// at least 3 of the remaining points on them, its vertices the points on at least 3 facets,
/// each loop in angular order; when the remaining points are flat, or that assembly does not
/// close, ConvexHull of the points instead. kEmpty when nothing remains; the result may be of
/// lower dimension than P (e.g. the cone touches P on an edge). Points within
/// relative_tolerance × |P| of a plane count as on it, so the vertices satisfy the halfspaces
/// to that tolerance; each offset is the max over all the remaining points.
Polytope Intersect(const Polytope& p, const HRep& halfspaces,
                   double relative_tolerance = kDefaultRelativeTolerance);

}  // namespace ukemi::polytopes
