#include <algorithm>
#include <cmath>

#include "engine/world/box_contact_tracker_internal.h"

namespace ukemi {

bool SphereBrickTracker::trackContact(const SimTK::Contact& prior, const SimTK::Transform& X_GS,
                                      const SimTK::ContactGeometry& sphere_geo,
                                      const SimTK::Transform& X_GB,
                                      const SimTK::ContactGeometry& brick_geo, SimTK::Real cutoff,
                                      SimTK::Contact& current) const {
  using SimTK::Vec3;
  const auto& sphere = SimTK::ContactGeometry::Sphere::getAs(sphere_geo);
  const auto& brick = SimTK::ContactGeometry::Brick::getAs(brick_geo);
  const double r = sphere.getRadius();
  const Vec3 h = brick.getHalfLengths();
  const Vec3 c_B = ~X_GB * X_GS.p();  // Sphere center in the brick frame.

  Vec3 q_B;           // Closest point of the brick's surface to the center.
  Vec3 n_B;           // Unit normal from the sphere center toward the brick.
  double depth = 0;   // Penetration r − distance (> 0 touching).
  const bool inside = std::abs(c_B[0]) <= h[0] && std::abs(c_B[1]) <= h[1] && std::abs(c_B[2]) <= h[2];
  if (!inside) {
    for (int i = 0; i < 3; ++i) q_B[i] = std::clamp(c_B[i], -h[i], h[i]);
    const Vec3 d = q_B - c_B;
    const double dist = d.norm();
    depth = r - dist;
    if (depth <= -cutoff || dist < 1e-12) {
      current.clear();
      return true;
    }
    n_B = d / dist;
  } else {
    // Center inside the box: push out through the nearest face.
    int axis = 0;
    double best = h[0] - std::abs(c_B[0]);
    for (int i = 1; i < 3; ++i)
      if (h[i] - std::abs(c_B[i]) < best) { best = h[i] - std::abs(c_B[i]); axis = i; }
    const double sign = c_B[axis] >= 0 ? 1.0 : -1.0;
    n_B = Vec3(0);
    n_B[axis] = -sign;  // From the center toward the inside of the box.
    depth = r + best;
  }
  // Express in the sphere's frame S (surface 1), as Simbody's SphereSphere tracker does.
  const SimTK::Transform X_SB = ~X_GS * X_GB;
  const SimTK::UnitVec3 normal_S(X_SB.R() * n_B, true);
  const Vec3 origin_S = (r - depth / 2) * normal_S.asVec3();
  current = SimTK::CircularPointContact(prior.getSurface1(), r, prior.getSurface2(),
                                        SimTK::Infinity, X_SB, r, depth, origin_S, normal_S);
  return true;
}

}  // namespace ukemi
