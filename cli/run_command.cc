#include "cli/run_command.h"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "cli/interrupt.h"
#include "cli/status_line.h"
#include "ukemi/exit_code.h"
#include "ukemi/loaded_scene.h"
#include "ukemi/out_dirs.h"
#include "ukemi/outputs.h"
#include "ukemi/parallel.h"
#include "ukemi/prechecks.h"
#include "ukemi/simulate.h"

namespace ukemi {

namespace {

/// One scene's result and where its outputs went.
struct Outcome {
  RunResult result;
  std::string out_dir;  ///< Empty when nothing was written.
};

/// Simulates a valid scene as run `index` of `status`, writes its outputs (with `plots`, its
/// plots too: a folder that cannot be written whole is a runtime failure, exit code 3), then
/// frees the recording: only the report is kept for the table and --junit.
Outcome RunOne(const LoadedScene& scene, size_t index, const OutputOptions& outputs,
               StatusLine& status) {
  Outcome o;
  status.RunStarted(index, scene.scenario->name, scene.scenario->world.sim.duration_s);
  RunOptions options;
  options.progress = [&status, index](double t) { return status.RunAdvanced(index, t); };
  o.result = Simulate(scene, options);
  status.RunEnded(index);
  RunResult& r = o.result;
  if (r.simulated) o.out_dir = WriteRunOutputs(r, outputs).out_dir;
  r.recording = Recording{};
  r.robot.reset();
  r.scenario.reset();
  return o;
}

/// Claims every valid scene's folder (and checks --junit FILE) before anything is simulated.
/// Prints each place that cannot be written; false when one cannot.
bool ClaimOutputs(const std::vector<LoadedScene>& scenes, const std::vector<std::string>& dirs,
                  const std::string& junit, std::vector<std::shared_ptr<OutputClaim>>& claims) {
  bool ok = true;
  for (size_t i = 0; i < scenes.size(); ++i) {
    if (!scenes[i].ok()) continue;
    std::string error;
    std::shared_ptr<OutputClaim> claim = ClaimRunFolder(dirs[i], error);
    if (!claim) {
      PrintToStderr(
          fmt::format("error: cannot write the outputs of {}: {}\n", scenes[i].path, error));
      ok = false;
    }
    claims.push_back(std::move(claim));
  }
  std::string error;
  if (!junit.empty() && !CheckOutputFile(junit, error)) {
    PrintToStderr(fmt::format("error: cannot write {}: {}\n", junit, error));
    ok = false;
  }
  return ok;
}

}  // namespace

ExitCode RunCommand(const CommandOptions& options) {
  std::string error;
  const std::optional<LoadOptions> load = MakeLoadOptions(options, error);
  if (!load) {
    PrintUsageError(error);
    return ExitCode::kInvalidInput;
  }
  std::vector<double> snapshots;
  for (const std::string& s : options.snapshots) {
    const std::optional<double> t = ParseTimeArgument(s);
    if (!t) {
      PrintUsageError("--snapshot expects a time such as 0.8s or 800ms, got '" + s + "'");
      return ExitCode::kInvalidInput;
    }
    snapshots.push_back(*t);
  }
  if (!options.video.empty() && options.scenes.size() != 1) {
    PrintUsageError("--video takes exactly one scene");
    return ExitCode::kInvalidInput;
  }
  InstallInterruptHandler();

  std::vector<LoadedScene> scenes;
  int valid = 0;
  for (const std::string& path : options.scenes) {
    scenes.push_back(LoadScene(path, *load));
    CheckSnapshotTimes(scenes.back(), snapshots, options.snapshots);
    valid += scenes.back().ok() ? 1 : 0;
  }
  const std::vector<std::string> dirs = SceneOutDirs(scenes, options.out);
  // Unwritable places are found before anything is simulated: nothing runs then (exit 3, or 2
  // when a scene is invalid too, after its diagnostics).
  std::vector<std::shared_ptr<OutputClaim>> claims;
  if (valid > 0 && !ClaimOutputs(scenes, dirs, options.junit, claims)) {
    ExitCode code = ExitCode::kRuntimeFailure;
    for (const LoadedScene& scene : scenes)
      if (!scene.ok()) {
        const RunResult invalid = Simulate(scene);
        PrintToStderr(invalid.messages);
        code = WorseExitCode(code, invalid.code);
      }
    return code;
  }
  StatusLine status(!options.quiet && StatusLine::StderrIsTerminal());
  status.RunsPlanned(static_cast<size_t>(valid));
  const bool unicode = StdoutIsUnicodeTerminal();

  std::vector<Outcome> outcomes(scenes.size());
  ExitCode code = ExitCode::kOk;
  RunInOrder(
      scenes.size(), options.jobs,
      [&](size_t i) {
        const LoadedScene& scene = scenes[i];
        if (!scene.ok()) {
          outcomes[i].result = Simulate(scene);  // The invalid input's result, at once.
        } else if (InterruptRequested()) {
          RunResult& r = outcomes[i].result;
          r.code = ExitCode::kInterrupted;
          r.report.file = scene.path;
          r.report.scenario = scene.scenario->name;
          r.messages = scene.path + ": not run (interrupted)\n";
        } else {
          OutputOptions outputs{dirs[i], options.video, snapshots};
          outputs.plots = options.plots;
          outputs.report = options.report;
          outcomes[i] = RunOne(scene, i, outputs, status);
        }
      },
      [&](size_t i) {
        const Outcome& o = outcomes[i];
        code = WorseExitCode(code, o.result.code);
        status.PrintAbove([&] {
          PrintToStderr(o.result.messages);
          if (o.result.simulated && (!options.quiet || o.result.code != ExitCode::kOk)) {
            std::fputs(FormatSummary(o.result, unicode).c_str(), stdout);
            if (!o.out_dir.empty()) std::printf("  outputs: %s\n", o.out_dir.c_str());
          }
        });
      });
  status.Close();

  if (!options.junit.empty()) {
    std::vector<RunReport> reports;
    for (const Outcome& o : outcomes) reports.push_back(o.result.report);
    if (!WriteJunit(options.junit, reports, error)) {
      PrintToStderr(fmt::format("error: cannot write {}: {}\n", options.junit, error));
      code = WorseExitCode(code, ExitCode::kRuntimeFailure);
    }
  }
  return code;
}

}  // namespace ukemi
