#pragma once
// PNG maps of a sweep of one or two varied keys: map_passed.png (each cell green when every run
// there passed, red when one failed, grey when none finished) and map_<metric>.png (the largest
// value of the metric in the cell, on a dark-blue → yellow scale). One key: one row of cells;
// two: the first key across, the second up. More than 200 distinct values on an axis (uniform
// samples) are binned into 200 equal intervals.
#include <string>
#include <vector>

#include "sweep/sweep_results.h"

namespace ukemi {

/// Writes the maps into `dir`; returns the paths written (none when the sweep varies more than
/// two keys or has no runs). Throws std::runtime_error when a file cannot be written.
std::vector<std::string> WriteSweepMaps(const std::string& dir, const SweepResults& results,
                                        const std::string& metric);

}  // namespace ukemi
