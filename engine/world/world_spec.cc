#include "engine/world/world_spec.h"

#include <cmath>

namespace ukemi {

double HertzStiffnessFromLinear(double k_n_per_m) {
  // Match f = 4/3·E·√R·δ^{3/2} to f = k·δ at R = 5 cm, δ = 1 cm (docs/scenario-language.md).
  constexpr double kRefRadius = 0.05, kRefDepth = 0.01;
  return 3.0 * k_n_per_m / (4.0 * std::sqrt(kRefRadius * kRefDepth));
}

}  // namespace ukemi
