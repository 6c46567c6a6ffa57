#include "dsl/cli/scene_runner.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>

#include "dsl/cli/control_hook_factory.h"
#include "dsl/cli/exit_status.h"
#include "dsl/cli/interrupt.h"
#include "dsl/expect/evaluate_expectations.h"
#include "dsl/report/junit_xml.h"
#include "dsl/report/summary_json.h"
#include "dsl/report/timeseries_csv.h"
#include "engine/world/world.h"
#ifdef UKEMI_HAVE_RENDER
#include "engine/render/video.h"
#endif

namespace ukemi {
namespace {

RunReport BaseReport(const ParsedScene& parsed) {
  RunReport report;
  report.file = parsed.path;
  if (parsed.scenario) {
    report.scenario = parsed.scenario->name;
    report.strategy = parsed.scenario->controller.strategy;
  } else {
    report.scenario = std::filesystem::path(parsed.path).stem().string();
  }
  return report;
}

SceneOutcome Invalid(const ParsedScene& parsed, std::string diagnostics) {
  SceneOutcome out;
  out.code = ExitCode::kInvalidInput;
  out.report = BaseReport(parsed);
  out.report.input_error = diagnostics;
  out.messages = std::move(diagnostics);
  return out;
}

#ifdef UKEMI_HAVE_RENDER
/// snapshot_0.8s.png for t = 0.8 s (millisecond resolution).
std::string SnapshotName(double t) {
  std::string number = fmt::format("{:.3f}", t);
  while (number.size() > 1 && number.back() == '0') number.pop_back();
  if (number.back() == '.') number.pop_back();
  return "snapshot_" + number + "s.png";
}

void Render(const Scenario& scenario, const RobotDescription& robot, const Recording& rec,
            const SceneRunSettings& settings, SceneOutcome& out) {
  const RenderInputs in{robot, scenario.world.surfaces, rec, scenario.controller.strategy,
                        scenario.name};
  if (!settings.video_path.empty()) {
    const RenderStatus status = RenderVideo(in, scenario.video, settings.video_path);
    if (!status.ok()) out.messages += "warning: no video: " + status.message + "\n";
  }
  std::vector<double> times = scenario.video.snapshot_times_s;
  times.insert(times.end(), settings.snapshot_times_s.begin(), settings.snapshot_times_s.end());
  for (double t : times) {
    const std::string png = (std::filesystem::path(settings.out_dir) / SnapshotName(t)).string();
    const RenderStatus status = RenderSnapshot(in, scenario.video, t, png);
    if (!status.ok())
      out.messages +=
          "warning: no snapshot at " + fmt::format("{:g}", t) + " s: " + status.message + "\n";
  }
}
#else
void Render(const Scenario& scenario, const RobotDescription&, const Recording&,
            const SceneRunSettings& settings, SceneOutcome& out) {
  if (!settings.video_path.empty() || !settings.snapshot_times_s.empty() ||
      !scenario.video.snapshot_times_s.empty())
    out.messages +=
        "warning: this build has no renderer (UKEMI_BUILD_RENDER=OFF): no video or "
        "snapshots\n";
}
#endif

void WriteOutputs(const Recording& rec, const RobotDescription& robot,
                  const SceneRunSettings& settings, SceneOutcome& out) {
  const std::filesystem::path dir(settings.out_dir);
  try {
    WriteSummaryJson((dir / "summary.json").string(), out.report);
    if (settings.write_timeseries)
      WriteTimeseriesCsv((dir / "timeseries.csv").string(), rec, &robot);
    WriteJunitXml((dir / "junit.xml").string(), {out.report});
    out.out_dir = settings.out_dir;
  } catch (const std::exception& e) {
    out.messages += fmt::format("error: cannot write the outputs: {}\n", e.what());
    out.code = WorseExitCode(out.code, ExitCode::kRuntimeFailure);
  }
}

/// What a checked scenario becomes before it runs: its robot, world and controller.
struct BuiltScene {
  std::optional<RobotDescription> robot;
  std::unique_ptr<World> world;
  std::unique_ptr<ControlHook> hook;
};

/// Resolves the scenario's names and builds its world and controller (shared by `check` and
/// `run`, so that both refuse exactly the same inputs). Returns the diagnostics-only outcome
/// when something is invalid; `diags` keeps the warnings otherwise.
std::optional<SceneOutcome> BuildScene(const ParsedScene& parsed, Scenario& scenario,
                                       DiagnosticList& diags, BuiltScene& built) {
  try {
    built.robot = ResolveScenario(scenario, diags);
    if (!built.robot) return Invalid(parsed, parsed.diagnostics + diags.Format());
    built.world = std::make_unique<World>(*built.robot, scenario.world);
    built.hook = MakeControlHook(scenario.controller, built.world->model());
  } catch (const InputError& e) {
    return Invalid(parsed, parsed.diagnostics + diags.Format() + e.Format());
  } catch (const std::exception& e) {
    return Invalid(parsed, parsed.diagnostics + diags.Format() +
                               fmt::format("{}: error: {}\n", parsed.path, e.what()));
  }
  return std::nullopt;
}

}  // namespace

ParsedScene ParseScene(const std::string& path, const ParseOptions& options) {
  ParsedScene parsed;
  parsed.path = path;
  DiagnosticList diags;
  try {
    parsed.scenario = ParseScenarioFile(path, options, diags);
  } catch (const InputError& e) {
    parsed.scenario.reset();
    parsed.diagnostics = e.Format();
  } catch (const std::exception& e) {
    parsed.scenario.reset();
    parsed.diagnostics = fmt::format("{}: error: {}\n", path, e.what());
  }
  parsed.diagnostics = diags.Format() + parsed.diagnostics;
  if (parsed.scenario && diags.has_errors()) parsed.scenario.reset();
  if (!parsed.scenario && parsed.diagnostics.empty())
    parsed.diagnostics = fmt::format("{}: error: invalid scenario\n", path);
  return parsed;
}

SceneOutcome InvalidSceneOutcome(const ParsedScene& parsed) {
  return Invalid(parsed, parsed.diagnostics);
}

SceneOutcome CheckScene(const ParsedScene& parsed) {
  if (!parsed.scenario) return InvalidSceneOutcome(parsed);
  Scenario scenario = *parsed.scenario;
  DiagnosticList diags;
  BuiltScene built;
  if (auto invalid = BuildScene(parsed, scenario, diags, built)) return std::move(*invalid);
  SceneOutcome out;
  out.report = BaseReport(parsed);
  out.messages = parsed.diagnostics + diags.Format();
  return out;
}

SceneOutcome RunScene(const ParsedScene& parsed, const SceneRunSettings& settings,
                      ProgressBar& progress) {
  if (!parsed.scenario) return InvalidSceneOutcome(parsed);
  auto scenario = std::make_unique<Scenario>(*parsed.scenario);
  DiagnosticList diags;
  BuiltScene built;
  if (auto invalid = BuildScene(parsed, *scenario, diags, built)) return std::move(*invalid);

  SceneOutcome out;
  out.simulated = true;
  out.report = BaseReport(parsed);
  out.messages = parsed.diagnostics + diags.Format();
  const int slot = progress.Start(scenario->name, scenario->world.sim.duration_s);
  const auto start = std::chrono::steady_clock::now();
  Recording rec;
  try {
    rec = built.world->Run(built.hook.get(), [&progress, slot](double t) {
      progress.Update(slot, t);
      return !InterruptRequested();
    });
  } catch (const RuntimeFailure& e) {
    rec.complete = false;
    rec.failure = fmt::format("{} (t = {:.4g} s)", e.what(), e.time_s());
  } catch (const std::exception& e) {
    rec.complete = false;
    rec.failure = e.what();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.Finish(slot);
  if (rec.wall_time_s <= 0) rec.wall_time_s = wall;

  RunReport& report = out.report;
  report.complete = rec.complete;
  report.failure = rec.failure;
  report.sim_time_s = SimulatedTime(rec);
  report.wall_time_s = rec.wall_time_s;
  report.metrics = ComputeMetrics(rec, MetricOptionsFor(*scenario));
  report.expectations = EvaluateExpectations(*scenario, rec, report.metrics, &*built.robot);

  if (InterruptRequested() && !rec.complete) {
    out.code = ExitCode::kInterrupted;
    if (report.failure.empty()) report.failure = "interrupted";
    out.messages += fmt::format("{}: interrupted at t = {:.4g} s; outputs marked incomplete\n",
                                parsed.path, report.sim_time_s);
  } else if (!rec.complete) {
    out.code = ExitCode::kRuntimeFailure;
    if (report.failure.empty()) report.failure = "the simulation stopped early";
    out.messages += fmt::format("{}: error: simulation failed at t = {:.4g} s: {}\n", parsed.path,
                                report.sim_time_s, report.failure);
  } else if (!AllPassed(report.expectations)) {
    out.code = ExitCode::kExpectationFailed;
  }

  WriteOutputs(rec, *built.robot, settings, out);
  if (!rec.t.empty() && out.code != ExitCode::kInterrupted)
    Render(*scenario, *built.robot, rec, settings, out);
  if (settings.keep_recording) {
    out.recording = std::make_unique<Recording>(std::move(rec));
    out.robot = std::make_unique<RobotDescription>(std::move(*built.robot));
    out.scenario = std::move(scenario);
  }
  return out;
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
