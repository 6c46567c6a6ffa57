#pragma once
// One scenario through the whole pipeline: parse → resolve the robot → build the World → run
// the strategy's controller → evaluate expectations → write summary.json, timeseries.csv,
// junit.xml (and the video / snapshots asked for). Never throws: every outcome is an exit code
// plus the messages to print.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/progress_bar.h"
#include "dsl/parse.h"
#include "report/run_report.h"
#include "dsl/scenario.h"
#include "engine/common/error.h"
#include "engine/robot/robot_description.h"
#include "engine/world/recording.h"

namespace ukemi {

/// A scenario file after parsing (no robot loaded yet).
struct ParsedScene {
  std::string path;                 ///< As given on the command line.
  std::optional<Scenario> scenario;  ///< nullopt: invalid, see `diagnostics`.
  std::string diagnostics;           ///< Formatted errors and warnings (may be empty).
};

/// Parses `path` with `options`; never throws.
ParsedScene ParseScene(const std::string& path, const ParseOptions& options);

/// What to do with a parsed scene besides simulating it.
struct SceneRunSettings {
  std::string out_dir;     ///< Folder for summary.json, timeseries.csv, junit.xml.
  std::string video_path;  ///< MP4 to render; empty: none.
  std::vector<double> snapshot_times_s;  ///< PNGs to render into out_dir, besides the scenario's.
  bool keep_recording = false;           ///< Keep the recording and robot in the outcome.
};

/// What happened to one scene.
struct SceneOutcome {
  ExitCode code = ExitCode::kOk;
  bool simulated = false;       ///< The scene was simulated: `report` has results.
  RunReport report;
  std::string out_dir;          ///< Where the outputs were written; empty if none were.
  std::string messages;         ///< For stderr: diagnostics, warnings, failures.
  std::unique_ptr<Recording> recording;       ///< With SceneRunSettings::keep_recording.
  std::unique_ptr<RobotDescription> robot;    ///< With SceneRunSettings::keep_recording.
  std::unique_ptr<Scenario> scenario;         ///< With SceneRunSettings::keep_recording.
};

/// The outcome of a scene that failed to parse (exit code 2, diagnostics as input_error).
SceneOutcome InvalidSceneOutcome(const ParsedScene& parsed);

/// Simulates a parsed (valid) scene and writes its outputs. `progress` may be disabled.
SceneOutcome RunScene(const ParsedScene& parsed, const SceneRunSettings& settings,
                      ProgressBar& progress);

/// `ukemi check`: resolves the robot and builds the World without simulating. Returns kOk or
/// kInvalidInput with the diagnostics in `messages`.
SceneOutcome CheckScene(const ParsedScene& parsed);

/// "0.8s", "800ms", "0.8" (seconds) → seconds; nullopt if malformed or negative.
std::optional<double> ParseTimeArgument(const std::string& text);

}  // namespace ukemi
