#include "cli/scene_runner.h"

#include <cmath>
#include <exception>
#include <filesystem>

#include "api/load_scene_internal.h"
#include "cli/exit_status.h"
#include "cli/interrupt.h"
#include "ukemi/outputs.h"
#include "ukemi/simulate.h"

namespace ukemi {
namespace {

/// The API's view of a parsed scene. Its diagnostics stay in ParsedScene::diagnostics (already
/// formatted) and are prepended to the outcome's messages by ToOutcome.
LoadedScene ToLoaded(const ParsedScene& parsed) {
  LoadedScene scene;
  scene.path = parsed.path;
  scene.scenario = parsed.scenario;
  return scene;
}

SceneOutcome ToOutcome(const ParsedScene& parsed, RunResult& result) {
  SceneOutcome out;
  out.code = result.code;
  out.simulated = result.simulated;
  out.report = std::move(result.report);
  out.messages = parsed.diagnostics + result.messages;
  if (!out.report.input_error.empty())
    out.report.input_error = parsed.diagnostics + out.report.input_error;
  return out;
}

}  // namespace

ParsedScene ParseScene(const std::string& path, const ParseOptions& options) {
  LoadedScene scene = LoadSceneWithParseOptions(path, options);
  ParsedScene parsed;
  parsed.path = path;
  parsed.scenario = std::move(scene.scenario);
  parsed.diagnostics = scene.FormatDiagnostics();
  return parsed;
}

SceneOutcome InvalidSceneOutcome(const ParsedScene& parsed) {
  SceneOutcome out;
  out.code = ExitCode::kInvalidInput;
  out.report.file = parsed.path;
  if (parsed.scenario) {
    out.report.scenario = parsed.scenario->name;
    out.report.strategy = parsed.scenario->controller.strategy;
  } else {
    out.report.scenario = std::filesystem::path(parsed.path).stem().string();
  }
  out.report.input_error = parsed.diagnostics;
  out.messages = parsed.diagnostics;
  return out;
}

SceneOutcome CheckScene(const ParsedScene& parsed) {
  if (!parsed.scenario) return InvalidSceneOutcome(parsed);
  RunResult result = Check(ToLoaded(parsed));
  return ToOutcome(parsed, result);
}

SceneOutcome RunScene(const ParsedScene& parsed, const SceneRunSettings& settings,
                      ProgressBar& progress) {
  if (!parsed.scenario) return InvalidSceneOutcome(parsed);
  const int slot = progress.Start(parsed.scenario->name, parsed.scenario->world.sim.duration_s);
  RunOptions options;
  options.progress = [&progress, slot](double t) {
    progress.Update(slot, t);
    return !InterruptRequested();
  };
  RunResult result = Simulate(ToLoaded(parsed), options);
  progress.Finish(slot);
  if (result.simulated) {
    const OutputStatus written = WriteOutputs(
        result, OutputOptions{settings.out_dir, settings.video_path, settings.snapshot_times_s});
    result.messages += written.messages;
    if (!written.ok) result.code = WorseExitCode(result.code, ExitCode::kRuntimeFailure);
    SceneOutcome out = ToOutcome(parsed, result);
    out.out_dir = written.out_dir;
    if (settings.keep_recording) {
      out.recording = std::make_unique<Recording>(std::move(result.recording));
      out.robot = std::make_unique<RobotDescription>(std::move(*result.robot));
      out.scenario = std::make_unique<Scenario>(std::move(*result.scenario));
    }
    return out;
  }
  return ToOutcome(parsed, result);
}

std::optional<double> ParseTimeArgument(const std::string& text) {
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::string unit = text.substr(used);
  while (!unit.empty() && unit.front() == ' ') unit.erase(unit.begin());
  if (unit == "ms")
    value /= 1000.0;
  else if (!unit.empty() && unit != "s")
    return std::nullopt;
  if (!std::isfinite(value) || value < 0) return std::nullopt;
  return value;
}

}  // namespace ukemi
