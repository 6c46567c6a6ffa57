#pragma once
// The standard outputs of a run (docs/outputs.md), written exactly as `ukemi run` writes them:
// summary.json, timeseries.csv and junit.xml in a folder, optionally the plots, an MP4 and PNG
// snapshots, and the console table. A run's folder is written whole under a temporary name and
// moved into place: it is complete or absent. ClaimRunFolder and ClaimOutputFolder check a
// place before anything is simulated and keep other processes from writing it meanwhile.
#include <memory>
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
  bool plots = false;      ///< Also the PNG plots (`--plots`, docs/outputs.md "Plots").
  bool timeseries = true;  ///< false: no timeseries.csv (a sweep's `--no-timeseries`).
  /// Also report.html, the run's offline page (`--report`, docs/outputs.md "The report").
  bool report = false;
};

struct OutputStatus {
  bool ok = false;      ///< Every requested file was written and is in place.
  std::string out_dir;  ///< Where; empty when nothing was written.
  /// Why not ok, without "error: " ("cannot write 'out/timeseries.csv': No space left on
  /// device"); empty when ok.
  std::string error;
  /// Errors (files that could not be written, with the system's reason) and warnings (no
  /// video: no EGL device, no ffmpeg, a build without the renderer), one per line. A failed
  /// video or snapshot is only a warning.
  std::string messages;
};

/// Writes the outputs of a simulated result (result.simulated); otherwise writes nothing and
/// says so. An interrupted run gets its files (marked incomplete) but no video.
///
/// The files go into `out_dir.tmp.<pid>` beside out_dir, which is then moved into place: an
/// earlier out_dir is replaced as a whole (never mixed with the new files). When a file cannot
/// be written, nothing is moved into place and an earlier out_dir is removed (no file there is
/// taken for this run's); ok is false. An existing out_dir that is not a run's folder
/// (RunFolderProblem) is left alone, and is an error.
OutputStatus WriteOutputs(const RunResult& result, const OutputOptions& options);

/// WriteOutputs, and what a failure means for the result: its messages are appended to
/// result.messages and, when not ok, the result becomes a runtime failure (kRuntimeFailure
/// unless worse) whose report is not complete ("outputs not written: REASON"), so that the
/// console table, `--junit FILE` and compare.json do not call it passed.
OutputStatus WriteRunOutputs(RunResult& result, const OutputOptions& options);

/// "" when `dir` may receive a run's folder as a whole: it does not exist, or it is a folder
/// holding only files a run writes (summary.json, timeseries.csv, junit.xml, run.json,
/// plot_*.png, snapshot_*.png, *.mp4, report.html, temporaries). Otherwise why not, naming `dir`
/// and the first other entry.
std::string RunFolderProblem(const std::string& dir);

/// A place claimed for writing, from before its runs are simulated until their outputs are
/// in place: holds the place's lock (PATH.lock, flock; the kernel releases it when the process
/// dies). Destroying the last copy releases it and removes the lock file.
struct OutputClaim;

/// Claims the folder of one run (`ukemi run`'s folder of a scene): creates its parent folders,
/// takes the lock `dir.lock` beside it, removes temporaries of `dir` left by dead processes, and
/// checks RunFolderProblem. nullptr with `error` (the path and the system's reason: read-only,
/// a path through a file, another process writing it, ...) otherwise. Claims this process
/// holds already are shared.
std::shared_ptr<OutputClaim> ClaimRunFolder(const std::string& dir, std::string& error);

/// Claims a folder that receives files and run folders (`ukemi compare`'s DIR, a sweep's DIR):
/// creates it and takes the lock `dir/<lock_name>.lock` inside it (which shows the folder is
/// writable). nullptr with `error` otherwise.
std::shared_ptr<OutputClaim> ClaimOutputFolder(const std::string& dir, const std::string& lock_name,
                                               std::string& error);

/// Checks, before simulating, that a file written on its own (`--junit FILE`) can be written:
/// its parent folders are created, a file can be created beside it, and `path` is no folder.
/// false with `error` otherwise.
bool CheckOutputFile(const std::string& path, std::string& error);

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
