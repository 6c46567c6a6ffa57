#pragma once
// The files of a finished sweep (`ukemi merge`, docs/outputs.md "Sweeps"), from the run folders
// of one or more output folders (its shards): sweep.csv, sweep.json, junit.xml and the PNG maps
// of one or two varied keys, and the push boundaries of a sweep over a push's magnitude.
#include <string>
#include <vector>

#include "engine/common/error.h"

namespace ukemi {

struct MergeResult {
  /// kOk: every run passed; kExpectationFailed or another run's code; kInvalidInput (see
  /// `error`, or the sweep is incomplete); kRuntimeFailure: a file could not be written.
  ExitCode code = ExitCode::kOk;
  /// Nothing merged: a metric no map can show (CheckMapMetric), no run found, a malformed
  /// run.json, runs of different sweeps, or a metric the runs do not have (the sentence lists
  /// the metrics).
  std::string error;
  /// "sweep 'NAME': 8 of 8 runs, 6 passed, 2 failed", then a line per push boundary
  /// ("  push 1 toward 90 deg: passed up to 150 N, failed from 200 N"), each ending in '\n'.
  std::string summary;
  std::string out_dir;
  std::vector<std::string> files;  ///< Written into out_dir, in order.
  /// After the summary: "error: the sweep is incomplete: ..." with the missing runs and a hint,
  /// or (no summary then) "error: cannot write the sweep outputs: ...".
  std::string messages;
};

/// The metrics a sweep map can show (`--metric`): the numeric metrics of summary.json, in its
/// order, without the timing ones (sweep.csv leaves those out: they change from run to run).
const std::vector<std::string>& MapMetrics();

/// "" when `metric` is one of MapMetrics(); otherwise the sentence to report (exit 2), naming
/// it (unknown, a timing metric, or not a number: landings, fall_type, ...) and listing them.
/// `ukemi sweep` and MergeSweep check it before anything runs or is read.
std::string CheckMapMetric(const std::string& metric);

/// Merges the runs found in `dirs` into `out`. `metric` names the summary.json metric of the
/// map (e.g. "imu_peak_mps2"; CheckMapMetric, else nothing is merged). `report`: also
/// out/report.html, the map as a page (polar for a push's direction × magnitude), each cell a
/// link to its run's report.html or summary.json (docs/outputs.md "The report"). Never throws.
MergeResult MergeSweep(const std::vector<std::string>& dirs, const std::string& out,
                       const std::string& metric, bool report = false);

}  // namespace ukemi
