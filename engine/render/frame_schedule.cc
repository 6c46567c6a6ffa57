#include "engine/render/frame_schedule.h"

#include <algorithm>
#include <cmath>

namespace ukemi {
namespace {
constexpr double kTimeTolerance = 1e-9;  // [s]: k / fps and recorded times differ by rounding.
}  // namespace

int CountFrames(double end_time_s, double fps) {
  if (!(end_time_s >= 0) || !(fps > 0)) return 1;
  return static_cast<int>(std::floor(end_time_s * fps + 1e-6)) + 1;
}

size_t SampleAtOrBefore(const std::vector<double>& t, double time) {
  const auto it = std::upper_bound(t.begin(), t.end(), time + kTimeTolerance);
  return it == t.begin() ? 0 : static_cast<size_t>(it - t.begin()) - 1;
}

}  // namespace ukemi
