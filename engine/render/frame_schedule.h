#pragma once
// Which simulated instants become frames: frame k shows t = k / fps (simulated time, not wall
// time), with the body poses of the last recorded sample at or before t.
#include <cstddef>
#include <vector>

namespace ukemi {

/// Number of frames for a recording that ends at `end_time_s`: every k ≥ 0 with k / fps ≤ end
/// (so the final state is shown), i.e. floor(end · fps) + 1 (a 3 s run at 30 fps: 91 frames).
int CountFrames(double end_time_s, double fps);

/// Index of the last sample with t[i] ≤ time (1 ns tolerance); 0 if time precedes them all.
/// `t` must be sorted and non-empty.
size_t SampleAtOrBefore(const std::vector<double>& t, double time);

}  // namespace ukemi
