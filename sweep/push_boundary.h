#pragma once
// For a sweep over a push's magnitude (`vary push.N.magnitude`): per direction, the largest
// magnitude at which every run passed and the smallest at which one failed.
#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep_results.h"

namespace ukemi {

struct PushBoundary {
  int push = 0;                        ///< 1-based push index.
  std::string direction;               ///< As the sweep wrote it ("90 deg"); "" when not varied.
  double direction_rad = 0;            ///< NaN when not varied.
  std::optional<double> max_passed_N;  ///< Largest magnitude whose runs all passed.
  std::optional<double> min_failed_N;  ///< Smallest magnitude with a failed run.
};

/// One entry per (push with a varied magnitude, direction), by push then direction.
std::vector<PushBoundary> ComputePushBoundaries(const SweepResults& results);

}  // namespace ukemi
