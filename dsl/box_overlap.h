#pragma once
// Whether two boxes (center, orientation, full size) overlap, by the separating-axis test.
#include <Eigen/Core>

#include "engine/world/world_spec.h"

namespace ukemi {

/// The depth [m] by which boxes `a` and `b` (SurfaceKind::kBox) interpenetrate along the axis
/// that separates them best; ≤ 0 when they are apart or only touch.
double BoxOverlapDepth(const SurfaceSpec& a, const SurfaceSpec& b);

}  // namespace ukemi
