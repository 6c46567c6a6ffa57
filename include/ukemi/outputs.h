#pragma once
// The standard outputs of a run (docs/outputs.md), written exactly as `ukemi run` writes them:
// summary.json, timeseries.csv and junit.xml in a folder, an optional MP4 and PNG snapshots,
// and the console table.
#include <string>
#include <vector>

#include "report/run_report.h"
#include "ukemi/run_result.h"

namespace ukemi {

struct OutputOptions {
  std::string out_dir;     ///< Receives summary.json, timeseries.csv, junit.xml (created).
  std::string video_path;  ///< MP4 of the run; empty: none.
  /// PNGs (out_dir/snapshot_<t>s.png) at these simulated times [s], besides the scenario's own.
  std::vector<double> snapshot_times_s;
};

struct OutputStatus {
  bool ok = false;      ///< The three files were written.
  std::string out_dir;  ///< Where; empty when nothing was written.
  /// Errors (files that could not be written) and warnings (no video: no EGL device, no
  /// ffmpeg, a build without the renderer), one per line. A failed video is only a warning.
  std::string messages;
};

/// Writes the outputs of a simulated result (result.simulated); otherwise writes nothing and
/// says so. An interrupted run gets its files (marked incomplete) but no video.
OutputStatus WriteOutputs(const RunResult& result, const OutputOptions& options);

/// One junit.xml with a test suite per report, in order (`ukemi run --junit`).
/// Returns false and sets `error` if the file cannot be written.
bool WriteJunit(const std::string& path, const std::vector<RunReport>& reports, std::string& error);

/// The table `ukemi run` prints: one row per expectation, the key metrics, the verdict.
/// `unicode`: ✓/✗ marks; otherwise PASS/FAIL.
std::string FormatSummary(const RunResult& result, bool unicode = false);

/// Whether stdout is a terminal whose locale (LC_ALL, LC_CTYPE, LANG) is UTF-8: the `unicode`
/// argument of FormatSummary that `ukemi run` passes.
bool StdoutIsUnicodeTerminal();

}  // namespace ukemi
