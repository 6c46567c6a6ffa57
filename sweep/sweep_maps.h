#pragma once
// PNG maps of a sweep of one or two varied keys: map_passed.png (each cell green when every run
// there passed, red when one failed, grey when none finished) and map_<metric>.png (the largest
// value of the metric in the cell, on a dark-blue → yellow scale, the value written in the cell
// when it fits). Drawn with plot/canvas.h (cairo, DejaVu Sans), deterministic.
// - A push's direction (a key ending in "direction", in rad, with two or more values) against
//   another numeric key: a polar map, the direction as the angle (counter-clockwise from +x,
//   +x to the right) and the other key as rings from the centre out; the directions labelled
//   outside the outer ring, the rings along the widest gap between directions.
// - Otherwise a grid: one key, one row of cells; two, the first key across, the second up; the
//   cells' values as tick labels on both axes.
// More than 200 distinct values on an axis (uniform samples) are binned into 200 equal intervals.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "image/image.h"
#include "sweep/sweep_results.h"

namespace ukemi {

struct SweepMapImage {
  Image image;
  bool polar = false;
  /// A pixel in the middle of each cell, by "<first key's value>|<second key's value>" (the
  /// second empty for one key), the values as the axis labels them.
  std::map<std::string, std::pair<int, int>> cell_centres;
};

/// One map (`pass_map`: map_passed.png's, else the metric's) without writing it; nullopt when
/// the sweep varies no key or more than two, or has no runs.
std::optional<SweepMapImage> DrawSweepMap(const SweepResults& results, const std::string& metric,
                                          bool pass_map);

/// Writes the maps into `dir` (each atomically); returns the paths written (none when the sweep
/// varies more than two keys or has no runs). Throws std::runtime_error when a file cannot be
/// written.
std::vector<std::string> WriteSweepMaps(const std::string& dir, const SweepResults& results,
                                        const std::string& metric);

}  // namespace ukemi
