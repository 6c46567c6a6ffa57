#pragma once
// timeseries.csv (docs/outputs.md): one row per recorded sample, one header row whose column
// names carry their units (`t_s`, `R_KNEE_P_q_rad`, `r_sole_fn_N`). Numbers as %.9g.
#include <ostream>
#include <string>
#include <vector>

#include "engine/robot/robot_description.h"
#include "engine/world/recording.h"

namespace ukemi {

/// Column names, in order. `robot` (optional) gives joint types: prismatic joints get metre and
/// newton units instead of radian and newton-metre ones.
std::vector<std::string> TimeseriesColumns(const Recording& recording,
                                           const RobotDescription* robot = nullptr);

/// Writes the header and every sample of `recording` as CSV (RFC 4180 quoting, '\n' rows).
void WriteTimeseriesCsv(std::ostream& out, const Recording& recording,
                        const RobotDescription* robot = nullptr);

/// The same into `path`, atomically.
void WriteTimeseriesCsv(const std::string& path, const Recording& recording,
                        const RobotDescription* robot = nullptr);

}  // namespace ukemi
