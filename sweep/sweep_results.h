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

/// A finished run. Its summary.json stays on disk, checked once by CollectSweepResults and read
/// again by each writer (ReadRunSummary): merge holds the run records, not the summaries.
struct SweepRun {
  RunRecord record;
  std::string folder;        ///< DIR/runs/<index>.
  bool has_summary = false;  ///< false: an invalid scenario (exit code 2), never simulated.
};

/// Indices first..last (inclusive) of runs with no finished result.
struct IndexRange {
  size_t first = 0, last = 0;
  size_t size() const { return last - first + 1; }
  bool operator==(const IndexRange&) const = default;
};

struct SweepResults {
  std::string sweep_id, scenario;
  size_t runs = 0;                 ///< In the whole sweep.
  std::vector<std::string> keys;   ///< Varied keys.
  std::vector<std::string> units;  ///< Their SI units.
  std::vector<SweepRun> found;     ///< Finished runs, by increasing index.
  /// Runs with no finished result, as ranges: a sweep of 10^9 runs with one finished has two.
  std::vector<IndexRange> missing;
  size_t missing_count = 0;  ///< Runs in `missing`.
  /// Deterministic metrics of summary.json, in its order (timing metrics left out).
  std::vector<std::string> metric_keys;

  bool complete() const { return missing.empty(); }
};

/// Reads every DIR/runs/<index>/run.json of `dirs` and checks its summary.json. Returns nullopt
/// with `error` naming the file when no run is found, a run.json is malformed or sits in another
/// index's folder, a simulated run's summary.json is missing, truncated or not this run's (its
/// scenario or verdict differ from run.json's), or the runs belong to different sweeps. A run
/// found in several folders is taken from the first.
std::optional<SweepResults> CollectSweepResults(const std::vector<std::string>& dirs,
                                                std::string& error);

/// The run's summary.json (null when it has none). Throws std::runtime_error naming the file
/// when it cannot be read or parsed any more.
nlohmann::ordered_json ReadRunSummary(const SweepRun& run);

/// Metrics that depend on the machine's speed, not on the run: not in sweep.csv.
bool IsTimingMetric(const std::string& key);

}  // namespace ukemi
