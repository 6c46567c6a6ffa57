#include "engine/robot/contact_spheres.h"

#include <algorithm>
#include <cmath>

#include "engine/robot/mesh_loader.h"

namespace ukemi {
namespace {

constexpr double kMeshSphereRadius = 0.01;     // [m] contact spheres placed on collision meshes
constexpr double kMeshSphereMergeDist = 0.03;  // [m] closer extreme points share one sphere
constexpr double kMeshPatchTolerance =
    0.002;  // [m] vertices this close to a bounding-box face touch it

}  // namespace

std::vector<CollisionSphere> ContactSpheresFor(const std::string& name, const Shape& s,
                                               const Pose& X_BG, const SourceLocation& where) {
  std::vector<CollisionSphere> out;
  if (s.kind == ShapeKind::kSphere) {
    out.push_back({name, X_BG.p, s.radius});
    return out;
  }
  std::vector<Eigen::Vector3d> points;  // Geometry frame.
  double r = kMeshSphereRadius;
  if (s.kind == ShapeKind::kBox) {
    r = std::min(kMeshSphereRadius, 0.5 * s.size.minCoeff());
    const Eigen::Vector3d h = 0.5 * s.size - Eigen::Vector3d::Constant(r);
    for (int k = 0; k < 8; ++k)
      points.emplace_back((k & 1 ? 1 : -1) * h.x(), (k & 2 ? 1 : -1) * h.y(),
                          (k & 4 ? 1 : -1) * h.z());
  } else if (s.kind == ShapeKind::kCylinder) {
    r = std::min({kMeshSphereRadius, s.radius, 0.5 * s.length});
    const double a = s.radius - r, z = 0.5 * s.length - r;
    for (double zz : {-z, z})
      for (int k = 0; k < 4; ++k)
        points.emplace_back(a * std::cos(k * M_PI / 2), a * std::sin(k * M_PI / 2), zz);
  } else {
    // Support-patch rule: on each of the 6 faces of the mesh's bounding box, the vertices that
    // touch it (within 2 mm) form a patch; its 4 corner-most vertices (extreme along the
    // face's diagonals) get spheres inset by r along the face normal. A flat sole gives its 4
    // corners; a rounded knee gives one point per side.
    const auto mesh = LoadMesh(s.mesh_path, where);
    std::vector<Eigen::Vector3d> verts;
    verts.reserve(mesh->vertices.size());
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const auto& v : mesh->vertices) {
      verts.push_back(v.cast<double>().cwiseProduct(s.scale));
      lo = lo.cwiseMin(verts.back());
      hi = hi.cwiseMax(verts.back());
    }
    // The −z face first: soles keep their corners when a side patch's point is close by.
    for (int a : {2, 0, 1}) {
      const int u = (a + 1) % 3, w = (a + 2) % 3;
      for (double sgn : {-1.0, 1.0}) {
        const double face = sgn > 0 ? hi[a] : lo[a];
        for (int k = 0; k < 4; ++k) {
          const double du = k & 1 ? 1 : -1, dw = k & 2 ? 1 : -1;
          double best = -1e300;
          const Eigen::Vector3d* arg = nullptr;
          for (const auto& p : verts) {
            if (std::abs(p[a] - face) > kMeshPatchTolerance) continue;
            const double score = du * p[u] + dw * p[w];
            if (score > best) {
              best = score;
              arg = &p;
            }
          }
          if (arg == nullptr) continue;
          Eigen::Vector3d c = *arg;
          c[a] -= sgn * r;
          bool near = false;
          for (const auto& q : points) near = near || (q - c).norm() < kMeshSphereMergeDist;
          if (!near) points.push_back(c);
        }
      }
    }
  }
  for (size_t i = 0; i < points.size(); ++i)
    out.push_back({name + "_" + std::to_string(i), X_BG * points[i], r});
  return out;
}

}  // namespace ukemi
