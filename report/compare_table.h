#pragma once
// The console table of `ukemi compare` (docs/cli.md): one column per strategy, the rows of
// IMU peak and its z part, the knee stop (whether and when), joint limit hits, torque ratio,
// first impact, rest time, passed.
#include <optional>
#include <string>
#include <vector>

#include "report/compare_report.h"
#include "engine/world/recording.h"

namespace ukemi {

/// A strategy's knee stop: `knee` is false when the run has no recording or its robot no joint
/// whose name contains KNEE; `hit` is the first stop contact of such a joint (nullopt: none).
struct KneeStop {
  bool knee = false;
  std::optional<StopHit> hit;
};

/// The first mechanical-stop contact (Recording::stop_hits, the episodes behind
/// Metrics::joint_limit_hits) of a joint whose name contains `part` (case-insensitive).
std::optional<StopHit> FirstStopHit(const Recording& recording, const std::string& part);

/// KneeStop of a run: `knee` if a joint name contains KNEE (case-insensitive), its first hit.
KneeStop KneeStopOf(const Recording& recording);

/// Rows: strategy, IMU peak, IMU peak z, knee stop hit ("no", "yes at 0.4813 s", "-"),
/// joint limit hits, max torque ratio, first impact, rest time, passed. `knee` is parallel to
/// `entries` (missing entries count as unknown).
std::string FormatStrategyTable(const std::vector<CompareEntry>& entries,
                                const std::vector<KneeStop>& knee);

}  // namespace ukemi
