#include "ukemi/compare.h"

#include <fmt/format.h>

#include <exception>
#include <filesystem>

#include "api/run_and_write.h"
#include "plot/run_plots.h"
#include "report/compare_report.h"
#include "report/compare_table.h"
#include "report_html/report_page.h"
#include "ukemi/exit_code.h"
#include "ukemi/out_dirs.h"
#include "ukemi/parallel.h"
#include "ukemi/simulate.h"
#ifdef UKEMI_HAVE_RENDER
#include "engine/render/video.h"
#endif

namespace ukemi {
namespace fs = std::filesystem;

namespace {

std::vector<CompareEntry> Entries(const Comparison& c) {
  std::vector<CompareEntry> entries;
  for (size_t i = 0; i < c.runs.size(); ++i)
    entries.push_back(CompareEntry{c.runs[i].report, c.run_dirs[i]});
  return entries;
}

}  // namespace

Comparison Compare(const std::string& scene_path, const CompareOptions& options) {
  Comparison c;
  c.strategies = options.strategies;
  const size_t n = options.strategies.size();
  std::vector<LoadedScene> scenes;
  for (const std::string& strategy : options.strategies) {
    LoadOptions load = options.load;
    load.strategy = strategy;
    scenes.push_back(LoadScene(scene_path, load));
  }
  c.out_dir = options.out_dir;
  if (c.out_dir.empty()) {
    std::string name = fs::path(scene_path).stem().string();
    for (const LoadedScene& s : scenes)
      if (s.scenario) {
        name = s.scenario->name;
        break;
      }
    c.out_dir = DefaultOutDir(name);
  }
  // The folders are checked before anything is simulated.
  bool any_valid = false;
  for (const LoadedScene& s : scenes) any_valid = any_valid || s.ok();
  if (any_valid) {
    std::string error;
    c.claim = ClaimOutputFolder(c.out_dir, "compare", error);
    for (size_t i = 0; i < n && c.claim; ++i) {
      if (!scenes[i].ok()) continue;
      error = RunFolderProblem((fs::path(c.out_dir) / Slugify(options.strategies[i])).string());
      if (!error.empty()) c.claim.reset();
    }
    if (!c.claim) {
      c.messages = "error: cannot write the outputs: " + error + "\n";
      c.code = ExitCode::kRuntimeFailure;
      return c;
    }
  }
  c.run_plots = options.plots;
  c.runs.resize(n);
  c.run_dirs.resize(n);
  if (options.observer) {
    size_t valid = 0;
    for (const LoadedScene& s : scenes) valid += s.ok() ? 1 : 0;
    options.observer->RunsPlanned(valid);
  }
  RunInOrder(
      n, options.jobs,
      [&](size_t i) {
        RunResult& run = c.runs[i];
        const std::string& strategy = options.strategies[i];
        if (!scenes[i].scenario) {
          run = Simulate(scenes[i]);
          run.report.strategy = strategy;
          return;
        }
        if (options.observer && options.observer->StopRequested()) {
          run.code = ExitCode::kInterrupted;
          run.report.scenario = scenes[i].scenario->name;
          run.report.file = scenes[i].path;
          run.report.strategy = strategy;
          run.messages = strategy + ": not run (interrupted)\n";
          return;
        }
        OutputOptions outputs;
        outputs.out_dir = (fs::path(c.out_dir) / Slugify(strategy)).string();
        outputs.plots = options.plots;
        run = SimulateAndWrite(scenes[i], options.observer, i, outputs, c.run_dirs[i]);
      },
      [&](size_t i) {
        c.code = WorseExitCode(c.code, c.runs[i].code);
        if (options.on_run) options.on_run(i, c.runs[i]);
      });
  return c;
}

namespace {

std::vector<KneeStop> KneeStops(const Comparison& c) {
  std::vector<KneeStop> knee;
  for (const RunResult& r : c.runs)
    knee.push_back(r.simulated ? KneeStopOf(r.recording, r.roles) : KneeStop{});
  return knee;
}

}  // namespace

std::string FormatComparison(const Comparison& c) {
  if (c.runs.empty()) return "";
  return c.runs.front().report.scenario + "\n" + FormatStrategyTable(Entries(c), KneeStops(c));
}

OutputStatus WriteComparisonJson(const Comparison& c) {
  OutputStatus status;
  try {
    WriteCompareJson((fs::path(c.out_dir) / "compare.json").string(), Entries(c), KneeStops(c));
    status.ok = true;
    status.out_dir = c.out_dir;
  } catch (const std::exception& e) {
    status.messages = fmt::format("error: cannot write compare.json: {}\n", e.what());
  }
  return status;
}

PlotStatus WriteComparisonPlots(const Comparison& c) {
  PlotStatus status;
  std::vector<StrategyRecording> runs;
  try {
    for (size_t i = 0; i < c.runs.size(); ++i) {
      const RunResult& r = c.runs[i];
      if (!r.simulated || !r.robot) continue;
      if (!c.run_dirs[i].empty() && !c.run_plots)
        WriteRunPlots(c.run_dirs[i], r.recording, *r.robot, r.roles);
      runs.push_back(StrategyRecording{c.strategies[i], &r.recording, &*r.robot, &r.roles});
    }
    status.files = WriteComparePlots(c.out_dir, runs);
    status.ok = true;
  } catch (const std::exception& e) {
    status.messages = fmt::format("error: cannot write the plots: {}\n", e.what());
  }
  return status;
}

OutputStatus WriteComparisonReport(const Comparison& c) {
  OutputStatus status;
  try {
    std::vector<PageRun> runs;
    std::string title;
    for (const RunResult& r : c.runs) {
      if (!r.simulated || !r.robot || !r.scenario) continue;
      if (title.empty()) title = r.scenario->name;
      runs.push_back(PageRun{r.report, r.recording, *r.robot, r.scenario->world.surfaces, r.roles,
                             &r.scenario->video});
    }
    if (runs.empty()) {
      status.messages = "error: cannot write the report: no run was simulated\n";
      return status;
    }
    WriteReportPage((fs::path(c.out_dir) / "report.html").string(), title, runs);
    status.ok = true;
    status.out_dir = c.out_dir;
  } catch (const std::exception& e) {
    status.messages = fmt::format("error: cannot write the report: {}\n", e.what());
  }
  return status;
}

#ifdef UKEMI_HAVE_RENDER
OutputStatus RenderComparison(const Comparison& c, const std::string& path) {
  OutputStatus status;
  std::vector<RenderInputs> runs;
  const Scenario* scenario = nullptr;
  for (const RunResult& r : c.runs) {
    if (!r.simulated || !r.robot || !r.scenario) continue;
    scenario = &*r.scenario;
    runs.push_back(RenderInputs{*r.robot, r.scenario->world.surfaces, r.recording,
                                r.scenario->controller.strategy, r.scenario->name});
  }
  if (runs.empty() || scenario == nullptr) return status;
  const RenderStatus s = RenderComparisonVideo(runs, scenario->video, path);
  if (s.ok()) {
    status.ok = true;
    status.out_dir = fs::path(path).parent_path().string();
  } else {
    status.messages = "warning: no video: " + s.message + "\n";
  }
  return status;
}
#else
OutputStatus RenderComparison(const Comparison&, const std::string&) {
  OutputStatus status;
  status.messages = "warning: this build has no renderer (UKEMI_BUILD_RENDER=OFF): no video\n";
  return status;
}
#endif

}  // namespace ukemi
