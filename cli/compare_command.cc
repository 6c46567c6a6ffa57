#include "cli/compare_command.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fmt/format.h>

#include "cli/exit_status.h"
#include "cli/interrupt.h"
#include "cli/ordered_parallel.h"
#include "cli/scene_runner.h"
#include "plot/run_plots.h"
#include "report/compare_report.h"
#include "report/compare_table.h"
#include "report/slug.h"
#ifdef UKEMI_HAVE_RENDER
#include "engine/render/video.h"
#endif

namespace ukemi {
namespace fs = std::filesystem;

namespace {

#ifdef UKEMI_HAVE_RENDER
void RenderComparison(const std::vector<SceneOutcome>& outcomes, const std::string& path) {
  std::vector<RenderInputs> runs;
  const Scenario* scenario = nullptr;
  for (const SceneOutcome& o : outcomes) {
    if (!o.recording || !o.robot || !o.scenario) continue;
    scenario = o.scenario.get();
    runs.push_back(RenderInputs{*o.robot, o.scenario->world.surfaces, *o.recording,
                                o.scenario->controller.strategy, o.scenario->name});
  }
  if (runs.empty() || scenario == nullptr) return;
  const RenderStatus status = RenderComparisonVideo(runs, scenario->video, path);
  if (!status.ok()) PrintToStderr("warning: no video: " + status.message + "\n");
}
#else
void RenderComparison(const std::vector<SceneOutcome>&, const std::string&) {
  PrintToStderr("warning: this build has no renderer (UKEMI_BUILD_RENDER=OFF): no video\n");
}
#endif

/// The per-run plots into each strategy's folder, then the overlays into `dir`. Returns false
/// (after printing why) when a plot cannot be written.
bool WritePlots(const std::vector<SceneOutcome>& outcomes,
                const std::vector<std::string>& strategies, const std::string& dir) {
  std::vector<StrategyRecording> runs;
  try {
    for (size_t i = 0; i < outcomes.size(); ++i) {
      const SceneOutcome& o = outcomes[i];
      if (!o.recording || !o.robot) continue;
      if (!o.out_dir.empty()) WriteRunPlots(o.out_dir, *o.recording, *o.robot);
      runs.push_back(StrategyRecording{strategies[i], o.recording.get(), o.robot.get()});
    }
    const std::vector<std::string> files = WriteComparePlots(dir, runs);
    std::string list;
    for (const std::string& f : files) list += (list.empty() ? "" : ", ") + f;
    if (!files.empty()) std::printf("  plots: %s/{%s}\n", dir.c_str(), list.c_str());
  } catch (const std::exception& e) {
    PrintToStderr(fmt::format("error: cannot write the plots: {}\n", e.what()));
    return false;
  }
  return true;
}

}  // namespace

ExitCode CompareCommand(const CommandOptions& options) {
  if (options.scenes.size() != 1) {
    PrintUsageError("compare takes exactly one scene");
    return ExitCode::kInvalidInput;
  }
  if (options.strategies.empty()) {
    PrintUsageError("--strategies needs at least one strategy");
    return ExitCode::kInvalidInput;
  }
  InstallInterruptHandler();
  std::vector<ParsedScene> parsed;
  std::string error;
  for (const std::string& strategy : options.strategies) {
    CommandOptions one = options;
    one.strategy = strategy;
    const std::optional<ParseOptions> parse = MakeParseOptions(one, error);
    if (!parse) {
      PrintUsageError(error);
      return ExitCode::kInvalidInput;
    }
    parsed.push_back(ParseScene(options.scenes.front(), *parse));
  }
  std::string dir = options.out;
  if (dir.empty()) {
    std::string name = fs::path(options.scenes.front()).stem().string();
    for (const ParsedScene& p : parsed)
      if (p.scenario) {
        name = p.scenario->name;
        break;
      }
    dir = (fs::path("results") / Slugify(name)).string();
  }

  int valid = 0;
  for (const ParsedScene& p : parsed) valid += p.scenario ? 1 : 0;
  ProgressBar progress(!options.quiet && ProgressBar::StderrIsTerminal(), valid);
  std::vector<SceneOutcome> outcomes(parsed.size());
  ExitCode code = ExitCode::kOk;
  RunOrdered(
      parsed.size(), options.jobs,
      [&](size_t i) {
        if (!parsed[i].scenario) {
          outcomes[i] = InvalidSceneOutcome(parsed[i]);
          outcomes[i].report.strategy = options.strategies[i];
          return;
        }
        if (InterruptRequested()) {
          outcomes[i].code = ExitCode::kInterrupted;
          outcomes[i].report.scenario = parsed[i].scenario->name;
          outcomes[i].report.file = parsed[i].path;
          outcomes[i].report.strategy = options.strategies[i];
          outcomes[i].messages = options.strategies[i] + ": not run (interrupted)\n";
          return;
        }
        SceneRunSettings settings;
        settings.out_dir = (fs::path(dir) / Slugify(options.strategies[i])).string();
        settings.keep_recording = true;  // The knee stop of the table, plots, video.
        outcomes[i] = RunScene(parsed[i], settings, progress);
      },
      [&](size_t i) {
        code = WorseExitCode(code, outcomes[i].code);
        progress.PrintAbove([&] { PrintToStderr(outcomes[i].messages); });
      });

  std::vector<CompareEntry> entries;
  std::vector<KneeStop> knee;
  for (const SceneOutcome& o : outcomes) {
    entries.push_back(CompareEntry{o.report, o.out_dir});
    knee.push_back(o.recording ? KneeStopOf(*o.recording) : KneeStop{});
  }
  std::printf("%s\n%s", entries.front().report.scenario.c_str(),
              FormatStrategyTable(entries, knee).c_str());
  try {
    WriteCompareJson((fs::path(dir) / "compare.json").string(), entries);
    std::printf("  outputs: %s\n", dir.c_str());
  } catch (const std::exception& e) {
    PrintToStderr(fmt::format("error: cannot write compare.json: {}\n", e.what()));
    code = WorseExitCode(code, ExitCode::kRuntimeFailure);
  }
  if (options.plots && !WritePlots(outcomes, options.strategies, dir))
    code = WorseExitCode(code, ExitCode::kRuntimeFailure);
  std::fflush(stdout);
  if (!options.video.empty()) RenderComparison(outcomes, options.video);
  return code;
}

}  // namespace ukemi
