#pragma once
// The finished runs of one sweep, gathered from the run folders of one or more output folders
// (the shards): what `ukemi merge` writes its files from.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sweep/run_record.h"

namespace ukemi {

struct SweepRun {
  RunRecord record;
  /// The run's summary.json; nullopt when it has none (an invalid scenario).
  std::optional<nlohmann::ordered_json> summary;
};

struct SweepResults {
  std::string sweep_id, scenario;
  size_t runs = 0;                 ///< In the whole sweep.
  std::vector<std::string> keys;   ///< Varied keys.
  std::vector<std::string> units;  ///< Their SI units.
  std::vector<SweepRun> found;     ///< Finished runs, by increasing index.
  std::vector<size_t> missing;     ///< Indices with no finished run.
  /// Deterministic metrics of summary.json, in its order (timing metrics left out).
  std::vector<std::string> metric_keys;

  bool complete() const { return missing.empty(); }
};

/// Reads every DIR/runs/<index>/run.json (and its summary.json) of `dirs`. Returns nullopt with
/// `error` when no run is found, a run.json is malformed, or the runs belong to different
/// sweeps. A run found in several folders is taken from the first.
std::optional<SweepResults> CollectSweepResults(const std::vector<std::string>& dirs,
                                                std::string& error);

/// Metrics that depend on the machine's speed, not on the run: not in sweep.csv.
bool IsTimingMetric(const std::string& key);

}  // namespace ukemi
