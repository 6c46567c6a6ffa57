#pragma once
// Hand-built surfaces for the landing tests.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "controller/landing/surface.h"

namespace ukemi::landing::testing {

inline PlanarSurface Ground(double z = 0.0) {
  PlanarSurface s;
  s.name = "ground";
  s.origin = {0, 0, z};
  return s;
}

/// Axis-aligned horizontal rectangle facing up, centred at `c`, half sizes hx, hy.
inline PlanarSurface Top(const Eigen::Vector3d& c, double hx, double hy,
                         const std::string& name = "top") {
  PlanarSurface s;
  s.name = name;
  s.origin = c;
  s.polygon = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  return s;
}

/// Vertical rectangle in the plane x = c.x(), facing −x, centred at c, half sizes along z, y.
inline PlanarSurface WallFacingMinusX(const Eigen::Vector3d& c, double hz, double hy) {
  PlanarSurface s;
  s.name = "wall";
  s.origin = c;
  s.normal = -Eigen::Vector3d::UnitX();
  s.u = Eigen::Vector3d::UnitZ();
  s.v = Eigen::Vector3d::UnitY();  // z × y = −x
  s.polygon = {{-hz, -hy}, {hz, -hy}, {hz, hy}, {-hz, hy}};
  return s;
}

/// The 5 exposed faces (top and 4 sides) of an axis-aligned box on the ground.
inline std::vector<PlanarSurface> BoxFaces(const Eigen::Vector3d& center_bottom, double hx,
                                           double hy, double hz) {
  std::vector<PlanarSurface> f;
  const Eigen::Vector3d c = center_bottom + Eigen::Vector3d(0, 0, hz);
  f.push_back(Top(c + Eigen::Vector3d(0, 0, hz), hx, hy, "box/top"));
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  struct Side {
    Eigen::Vector3d n;
    double h;
    double hu;
  };
  for (const Side& side : {Side{X, hx, hy}, Side{-X, hx, hy}, Side{Y, hy, hx}, Side{-Y, hy, hx}}) {
    PlanarSurface s;
    s.name = "box/side";
    s.normal = side.n;
    s.origin = c + side.h * side.n;
    s.u = Z;
    s.v = side.n.cross(Z);  // u × v = z × (n × z) = n for a horizontal n.
    s.polygon = {{-hz, -side.hu}, {hz, -side.hu}, {hz, side.hu}, {-hz, side.hu}};
    f.push_back(s);
  }
  return f;
}

}  // namespace ukemi::landing::testing
