#pragma once
// The console table of `ukemi compare` (docs/cli.md): one column per strategy, the rows of
// fall detection, IMU peak and its z part, the knee stop (whether and when), joint limit hits,
// torque ratio, excursion, first impact, the least singularity angle, rest time, the QP solves
// and failures, passed. compare.json carries the same rows (CompareJson).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "controller/robot/joint_roles.h"
#include "engine/world/recording.h"
#include "report/compare_report.h"

namespace ukemi {

/// A strategy's knee stop: `knee` is false when the run has no recording or its roles
/// (JointRoles::knee) name no knee the recording has; `hit` is the first stop contact of a
/// knee (nullopt: none).
struct KneeStop {
  bool knee = false;
  std::optional<StopHit> hit;
};

/// The first mechanical-stop contact (Recording::stop_hits, the episodes behind
/// Metrics::joint_limit_hits) of one of `joints`; nullopt when none touched a stop.
std::optional<StopHit> FirstStopHit(const Recording& recording,
                                    const std::vector<std::string>& joints);

/// KneeStop of a run: `knee` if the roles name a knee (left or right) the recording has, and
/// the first stop hit of the knees.
KneeStop KneeStopOf(const Recording& recording, const JointRoles& roles);

/// One row of the table: its label and one cell per entry.
using TableRow = std::pair<std::string, std::vector<std::string>>;

/// The rows (after the strategy header): fall detected ("yes at 0.12 s", "no"), IMU peak, IMU
/// peak z, knee stop hit ("no", "yes at 0.4813 s", "-"), joint limit hits, max torque ratio,
/// max excursion, first impact, least singularity angle ("-" when not measured), rest time,
/// QP solves, QP failures, QP relaxed ("-" for the three when no QP ran), passed. `knee` is
/// parallel to `entries` (missing entries count as unknown). An entry refused as invalid input has
/// "-" everywhere and "invalid" in passed.
std::vector<TableRow> StrategyTableRows(const std::vector<CompareEntry>& entries,
                                        const std::vector<KneeStop>& knee);

/// The header row `strategy` and StrategyTableRows, aligned.
std::string FormatStrategyTable(const std::vector<CompareEntry>& entries,
                                const std::vector<KneeStop>& knee);

}  // namespace ukemi
