#include "controller/fall/environment.h"

#include <Eigen/Geometry>
#include <cmath>

namespace ukemi::fall {

namespace {
// A surface that faces up: its normal within 30° of up (a ground, a top; not a wall).
const double kFacesUp = std::cos(M_PI / 6);
}  // namespace

std::vector<PlanarSurface> PlanarSurfaces(const std::vector<SurfaceSpec>& surfaces) {
  std::vector<PlanarSurface> out;
  for (const SurfaceSpec& s : surfaces) {
    switch (s.kind) {
      case SurfaceKind::kGround: {
        PlanarSurface p;
        p.name = s.name;
        p.origin = Eigen::Vector3d(0, 0, s.height);
        out.push_back(p);
        break;
      }
      case SurfaceKind::kPlane: {
        PlanarSurface p;
        p.name = s.name;
        p.origin = s.position;
        p.normal = s.normal.normalized();
        const Eigen::Vector3d seed =
            std::abs(p.normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        p.v = p.normal.cross(seed).normalized();
        p.u = p.v.cross(p.normal);
        out.push_back(p);
        break;
      }
      case SurfaceKind::kBox: {
        // Faces: +z (top), ±x, ±y of the box frame; the bottom rests on the ground.
        const Eigen::Vector3d h = 0.5 * s.size;
        struct Face {
          const char* name;
          int axis;
          double sign;
        };
        for (const Face f : {Face{"top", 2, 1}, Face{"+x", 0, 1}, Face{"-x", 0, -1},
                             Face{"+y", 1, 1}, Face{"-y", 1, -1}}) {
          PlanarSurface p;
          p.name = s.name + "/" + f.name;
          const Eigen::Vector3d n_S = f.sign * Eigen::Vector3d::Unit(f.axis);
          const int a1 = (f.axis + 1) % 3, a2 = (f.axis + 2) % 3;
          // In-plane axes with u × v = n.
          Eigen::Vector3d u_S = Eigen::Vector3d::Unit(a1), v_S = Eigen::Vector3d::Unit(a2);
          if (u_S.cross(v_S).dot(n_S) < 0) std::swap(u_S, v_S);
          auto axis_of = [](const Eigen::Vector3d& e) {
            return e(0) != 0 ? 0 : (e(1) != 0 ? 1 : 2);
          };
          const double hu = h(axis_of(u_S)), hv = h(axis_of(v_S));
          p.normal = s.R_WS * n_S;
          p.u = s.R_WS * u_S;
          p.v = s.R_WS * v_S;
          p.origin = s.position + s.R_WS * (n_S * h(f.axis));
          p.polygon = {{-hu, -hv}, {hu, -hv}, {hu, hv}, {-hu, hv}};
          out.push_back(p);
        }
        break;
      }
      case SurfaceKind::kMesh:
        break;  // World refuses meshes.
    }
  }
  return out;
}

int SupportSurface(const std::vector<PlanarSurface>& surfaces, const Eigen::Vector3d& p_W) {
  int best = -1;
  double best_height = -INFINITY;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    const PlanarSurface& s = surfaces[i];
    if (s.normal.z() < kFacesUp) continue;
    const double d = s.SignedDistance(p_W);
    if (d < -0.05) continue;  // The point is below it.
    // The point's projection must lie on the surface.
    const Eigen::Vector2d x = s.ToPlane(p_W);
    bool inside = true;
    for (size_t k = 0; k < s.polygon.size() && inside; ++k) {
      const Eigen::Vector2d a = s.polygon[k], b = s.polygon[(k + 1) % s.polygon.size()];
      const Eigen::Vector2d e = b - a, r = x - a;
      inside = e.x() * r.y() - e.y() * r.x() >= 0;
    }
    if (!inside) continue;
    const double height = s.origin.z();
    if (height > best_height) {
      best_height = height;
      best = static_cast<int>(i);
    }
  }
  return best;
}

bool FacesUp(const Eigen::Vector3d& n, const Eigen::Vector3d& up) { return n.dot(up) >= kFacesUp; }

bool GroundLanding(const Eigen::Vector3d& n, const Eigen::Vector3d& point,
                   const Eigen::Vector3d& ground_origin, const Eigen::Vector3d& up,
                   double max_height) {
  return FacesUp(n, up) && (point - ground_origin).dot(up) < max_height;
}

Eigen::MatrixXd InPlaneAxes(const PlanarSurface& s) {
  Eigen::MatrixXd axes(2, 3);
  axes << s.u.transpose(), s.v.transpose();
  return axes;
}

}  // namespace ukemi::fall
