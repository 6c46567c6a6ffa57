#pragma once
// Helpers shared by polytope.cc (hulls, degenerate polytopes, friction cones), zonotope.cc (the
// box image, Eq. 4.6–4.7) and intersect.cc (∩ halfspaces): not part of the module's interface.
#include <Eigen/Core>
#include <vector>

#include "controller/polytopes/polytope.h"

namespace ukemi::polytopes::internal {

using Loop = std::vector<Eigen::Vector3d>;

inline constexpr double kPi = 3.14159265358979323846;

// One halfspace g·f ≤ h, g unit.
struct Row {
  Eigen::Vector3d g;
  double h;
};

/// The rows as an HRep.
HRep ToHRep(const std::vector<Row>& rows);
/// The supporting halfspace of direction g (unit) over the vertices: h = max g·v.
Row Support(const Eigen::Vector3d& g, const Eigen::Matrix3Xd& vertices);
/// Counter-clockwise order about `axis` of points around their mean (a convex polygon).
std::vector<int> OrderAround(const std::vector<Eigen::Vector3d>& points,
                             const Eigen::Vector3d& axis);
/// The columns without near-duplicates (within eps, the first kept).
Eigen::Matrix3Xd Unique(const Eigen::Matrix3Xd& pts, double eps);
/// Whether vertex loops close a consistently oriented polyhedral sphere (Euler's V − E + F = 2).
bool ClosedSurface(const std::vector<std::vector<int>>& faces, int nv);
/// The canonical form: vertices in lexicographic order, the loops renumbered.
void SortVertices(Polytope& p);

}  // namespace ukemi::polytopes::internal
