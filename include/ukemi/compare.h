#pragma once
// One scenario under several strategies, side by side (`ukemi compare`, docs/cli.md): each
// strategy's run with its standard outputs in OUT/<strategy>/, then, on request, the table,
// OUT/compare.json, the plots overlaying the strategies and the side-by-side video.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/common/error.h"
#include "ukemi/load_options.h"
#include "ukemi/outputs.h"
#include "ukemi/plots.h"
#include "ukemi/run_observer.h"
#include "ukemi/run_result.h"

namespace ukemi {

struct CompareOptions {
  /// How the scene is read; `strategy` is replaced by each of `strategies` in turn.
  LoadOptions load;
  std::vector<std::string> strategies;  ///< At least one; built-in names or "external".
  /// Receives OUT/<Slugify(strategy)>/ per run and compare.json; empty: DefaultOutDir() of the
  /// scenario name (the file's stem when no run's scenario is valid).
  std::string out_dir;
  int jobs = 1;  ///< Strategies simulated at once (RunInOrder, parallel.h).
  /// Each run's plots are written with its folder (as `ukemi run --plots`), before it is moved
  /// into place; WriteComparisonPlots then writes only the overlays.
  bool plots = false;
  /// Sees each simulation (index: the strategy's position); may stop them. Not owned; null:
  /// none.
  RunObserver* observer = nullptr;
  /// Called once per strategy in order, as soon as its run and those before it have ended and
  /// written their outputs, one call at a time (RunInOrder's `done`).
  std::function<void(size_t index, const RunResult& run)> on_run;
};

/// The runs of a comparison, in strategy order.
struct Comparison {
  /// The worst of the runs' codes (WorseExitCode); kRuntimeFailure with no runs when the folder
  /// cannot be written (`messages`).
  ExitCode code = ExitCode::kOk;
  std::string out_dir;  ///< Where compare.json and the overlays go.
  /// Checked before anything is simulated: why OUT or a run's folder in it cannot be written
  /// ("error: cannot write the outputs: ..."); nothing was simulated then.
  std::string messages;
  /// OUT claimed (its lock OUT/compare.lock) until the comparison is destroyed: keeps a second
  /// process from writing it meanwhile.
  std::shared_ptr<OutputClaim> claim;
  bool run_plots = false;  ///< CompareOptions::plots: each run's plots are in its folder.
  std::vector<std::string> strategies;
  /// One per strategy. A simulated run keeps its recording, robot and scenario (the table's
  /// knee stop, the plots, the video); its `messages` include output warnings and errors.
  /// A run not started after RunObserver::StopRequested() has code kInterrupted and the message
  /// "STRATEGY: not run (interrupted)".
  std::vector<RunResult> runs;
  std::vector<std::string> run_dirs;  ///< Each run's output folder; "" when none was written.
};

/// Loads the scene once per strategy, claims OUT (ClaimOutputFolder) and checks each run's
/// folder in it before simulating anything, then simulates each run, writing its summary.json,
/// timeseries.csv and junit.xml (WriteRunOutputs). Never throws for bad input: an invalid scene
/// gives runs with kInvalidInput and their diagnostics. Empty `strategies`: an empty comparison.
Comparison Compare(const std::string& scene_path, const CompareOptions& options);

/// The first run's scenario name on a line, then the table of `ukemi compare`: a column per
/// strategy, rows fall detected, IMU peak, its z part, knee stop hit, joint limit hits, torque
/// ratio, excursion, first impact, least singularity angle, rest time, QP solves, QP failures,
/// passed (docs/cli.md).
std::string FormatComparison(const Comparison& comparison);

/// Writes OUT/compare.json ({"scenario", "file", "runs": [{"strategy", "out", "passed",
/// "complete", "metrics", "table"}]}, docs/outputs.md). messages: "error: cannot write
/// compare.json: ...".
OutputStatus WriteComparisonJson(const Comparison& comparison);

/// Each simulated run's plots into its folder (WritePlots; not when comparison.run_plots: they
/// are there already), then the overlays into OUT:
/// plot_knee.png, plot_imu_z.png and, for a strategy "adaptive", its gains and torques.
/// `files`: the overlays written.
PlotStatus WriteComparisonPlots(const Comparison& comparison);

/// Writes OUT/report.html (docs/outputs.md "The report"): the simulated runs side by side on
/// one page, their plots overlaid and their replays on one scrubber. messages: "error: cannot
/// write the report: ...".
OutputStatus WriteComparisonReport(const Comparison& comparison);

/// Renders the simulated runs side by side into an MP4 at `path`. A video that cannot be made
/// (no EGL device, no ffmpeg, a build without the renderer) is a warning in `messages`.
OutputStatus RenderComparison(const Comparison& comparison, const std::string& path);

}  // namespace ukemi
