#include "engine/world/world_spec.h"

#include <cmath>

namespace ukemi {

double HertzStiffnessFromLinear(double k_n_per_m) {
  // Match f = 4/3·E·√R·δ^{3/2} to f = k·δ at R = 5 cm, δ = 1 cm (docs/scenario-language.md).
  constexpr double kRefRadius = 0.05, kRefDepth = 0.01;
  return 3.0 * k_n_per_m / (4.0 * std::sqrt(kRefRadius * kRefDepth));
}

}  // namespace ukemi

namespace ukemi {

double SignedDistance(const SurfaceSpec& s, const Eigen::Vector3d& p) {
  switch (s.kind) {
    case SurfaceKind::kGround:
      return p.z() - s.height;
    case SurfaceKind::kPlane:
      return s.normal.normalized().dot(p - s.position);
    case SurfaceKind::kBox: {
      const Eigen::Vector3d q = s.R_WS.transpose() * (p - s.position);
      const Eigen::Vector3d h = 0.5 * s.size;
      const Eigen::Vector3d d = q.cwiseAbs() - h;
      const double outside = d.cwiseMax(0.0).norm();
      return outside > 0 ? outside : d.maxCoeff();
    }
    case SurfaceKind::kMesh:
      break;
  }
  return 1e300;
}

}  // namespace ukemi
