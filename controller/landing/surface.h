#pragma once
// A planar surface of the environment as the fall controller sees it (thesis §3.2.1: "the
// available planar surfaces", which a SLAM module would return; here the scenario's surfaces).
// The ground, each face of a box (top and sides), a table top, a wall, a plane, a mattress top.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace ukemi {

struct PlanarSurface {
  std::string name;    ///< Scenario surface name, with the face for boxes ("table/top").
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< A point of the plane, world [m].
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< Outward unit normal, world.
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();       ///< In-plane unit axes, u × v = normal.
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  /// Convex polygon in (u, v) coordinates about `origin`, counter-clockwise seen from the
  /// normal side. Empty: the plane is unbounded (the ground).
  std::vector<Eigen::Vector2d> polygon;

  Eigen::Vector2d ToPlane(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d d = p_W - origin;
    return {d.dot(u), d.dot(v)};
  }
  Eigen::Vector3d ToWorld(const Eigen::Vector2d& p_S) const { return origin + p_S.x() * u + p_S.y() * v; }
  double SignedDistance(const Eigen::Vector3d& p_W) const { return (p_W - origin).dot(normal); }
};

}  // namespace ukemi
