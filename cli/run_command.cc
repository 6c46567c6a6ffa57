#include "cli/run_command.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fmt/format.h>
#include <set>

#include "cli/exit_status.h"
#include "cli/interrupt.h"
#include "cli/ordered_parallel.h"
#include "cli/scene_runner.h"
#include "plot/run_plots.h"
#include "report/console_summary.h"
#include "report/junit_xml.h"
#include "report/slug.h"

namespace ukemi {
namespace fs = std::filesystem;

namespace {

/// Output folder of each valid scene: DIR for a single scene, DIR/<slug> for several (slugs made
/// unique with _2, _3, ... in command-line order).
std::vector<std::string> OutDirs(const std::vector<ParsedScene>& parsed, const std::string& out) {
  std::vector<std::string> dirs(parsed.size());
  std::set<std::string> used;
  for (size_t i = 0; i < parsed.size(); ++i) {
    if (!parsed[i].scenario) continue;
    const std::string base = Slugify(parsed[i].scenario->name);
    std::string slug = base;
    for (int k = 2; used.count(slug) != 0; ++k) slug = base + "_" + std::to_string(k);
    used.insert(slug);
    if (parsed.size() == 1 && !out.empty())
      dirs[i] = out;
    else
      dirs[i] = (fs::path(out.empty() ? "results" : out) / slug).string();
  }
  return dirs;
}

/// `--plots`: the standard set into the run's output folder (plot/run_plots.h), then frees
/// the recording. A plot that cannot be written is a runtime failure (exit code 3).
void WritePlots(SceneOutcome& o) {
  if (o.recording && o.robot && !o.out_dir.empty()) {
    try {
      WriteRunPlots(o.out_dir, *o.recording, *o.robot);
    } catch (const std::exception& e) {
      o.messages += fmt::format("error: cannot write the plots: {}\n", e.what());
      o.code = WorseExitCode(o.code, ExitCode::kRuntimeFailure);
    }
  }
  o.recording.reset();
  o.robot.reset();
  o.scenario.reset();
}

}  // namespace

ExitCode RunCommand(const CommandOptions& options) {
  std::string error;
  const std::optional<ParseOptions> parse = MakeParseOptions(options, error);
  if (!parse) {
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

  std::vector<ParsedScene> parsed;
  int valid = 0;
  for (const std::string& path : options.scenes) {
    parsed.push_back(ParseScene(path, *parse));
    valid += parsed.back().scenario ? 1 : 0;
  }
  const std::vector<std::string> dirs = OutDirs(parsed, options.out);
  ProgressBar progress(!options.quiet && ProgressBar::StderrIsTerminal(), valid);
  const bool unicode = StdoutIsUtf8Terminal();

  std::vector<SceneOutcome> outcomes(parsed.size());
  ExitCode code = ExitCode::kOk;
  RunOrdered(
      parsed.size(), options.jobs,
      [&](size_t i) {
        if (!parsed[i].scenario) {
          outcomes[i] = InvalidSceneOutcome(parsed[i]);
        } else if (InterruptRequested()) {
          outcomes[i].code = ExitCode::kInterrupted;
          outcomes[i].report.file = parsed[i].path;
          outcomes[i].report.scenario = parsed[i].scenario->name;
          outcomes[i].messages = parsed[i].path + ": not run (interrupted)\n";
        } else {
          SceneRunSettings settings;
          settings.out_dir = dirs[i];
          settings.video_path = options.video;
          settings.snapshot_times_s = snapshots;
          settings.keep_recording = options.plots;
          outcomes[i] = RunScene(parsed[i], settings, progress);
          if (options.plots) WritePlots(outcomes[i]);
        }
      },
      [&](size_t i) {
        const SceneOutcome& o = outcomes[i];
        code = WorseExitCode(code, o.code);
        progress.PrintAbove([&] {
          PrintToStderr(o.messages);
          if (o.simulated && (!options.quiet || o.code != ExitCode::kOk)) {
            std::fputs(FormatConsoleSummary(o.report, unicode).c_str(), stdout);
            if (!o.out_dir.empty()) std::printf("  outputs: %s\n", o.out_dir.c_str());
          }
        });
      });

  if (!options.junit.empty()) {
    std::vector<RunReport> reports;
    for (const SceneOutcome& o : outcomes) reports.push_back(o.report);
    try {
      WriteJunitXml(options.junit, reports);
    } catch (const std::exception& e) {
      PrintToStderr(fmt::format("error: cannot write {}: {}\n", options.junit, e.what()));
      code = WorseExitCode(code, ExitCode::kRuntimeFailure);
    }
  }
  return code;
}

}  // namespace ukemi
