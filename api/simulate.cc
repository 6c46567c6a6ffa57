#include "ukemi/simulate.h"

#include <fmt/format.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <memory>

#include "api/control_hook_factory.h"
#include "api/standing_checks.h"
#include "controller/robot/fall_robot.h"
#include "controller/robot/joint_roles.h"
#include "dsl/parse.h"
#include "dsl/suggest.h"
#include "engine/world/world.h"
#include "expect/evaluate_expectations.h"
#include "ukemi/data_dirs.h"
#include "ukemi/load_options.h"

namespace ukemi {

namespace {

/// The strategy a report names: the built-in one, or "external:NAME".
std::string StrategyLabel(const ControllerSpec& spec, const RunOptions& options) {
  if (options.hook) return "external:" + options.hook_name;
  if (spec.strategy == "external") return "external:" + spec.external;
  return spec.strategy;
}

RunResult BaseResult(const LoadedScene& scene, const RunOptions& options) {
  RunResult result;
  result.report.file = scene.path;
  result.diagnostics = scene.diagnostics;
  if (scene.scenario) {
    result.report.scenario = scene.scenario->name;
    result.report.strategy = StrategyLabel(scene.scenario->controller, options);
  } else {
    result.report.scenario = std::filesystem::path(scene.path).stem().string();
  }
  return result;
}

std::string Format(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += FormatDiagnostic(d);
  return out;
}

/// Marks `result` as invalid input with its diagnostics (scene's first, then `more`).
void MakeInvalid(RunResult& result, const std::vector<Diagnostic>& more) {
  result.code = ExitCode::kInvalidInput;
  result.diagnostics.insert(result.diagnostics.end(), more.begin(), more.end());
  result.messages = Format(result.diagnostics);
  result.report.input_error = result.messages;
}

/// The controller of `spec` for a run, or throws InputError at the scenario's controller.
std::unique_ptr<ControlHook> MakeHook(const Scenario& scenario, const RobotModel& model,
                                      const RunOptions& options) {
  const ControllerSpec& spec = scenario.controller;
  if (spec.strategy != "external") {
    return MakeControlHook(scenario, model, StandardRobotDirs());
  }
  const ControllerRegistry* registry = options.controllers;
  const std::vector<std::string> names = registry ? registry->names() : std::vector<std::string>{};
  if (!registry || !registry->Contains(spec.external)) {
    const std::string hint =
        names.empty() ? "this program registers no external controllers: 'controller external' "
                        "names a controller registered by a program that embeds ukemi "
                        "(docs/library.md)"
                      : NameHint(spec.external, names, "registered controllers", 100);
    throw InputError(spec.external_where,
                     "no external controller named '" + spec.external + "' is registered", hint,
                     spec.external_source_line);
  }
  std::unique_ptr<ControlHook> hook = registry->Make(spec.external, model, spec);
  if (!hook)
    throw InputError(
        spec.external_where,
        "the factory of external controller '" + spec.external + "' returned no controller", "",
        spec.external_source_line);
  return hook;
}

/// A checked scenario ready to run. Members in dependency order: the hook uses the world's
/// model and the world the robot, so they are destroyed hook first.
struct Prepared {
  Scenario scenario;
  std::optional<RobotDescription> robot;
  std::unique_ptr<World> world;
  std::unique_ptr<ControlHook> owned_hook;
  ControlHook* hook = nullptr;
  /// The robot's fall-controller file, when it has one that reads (any strategy).
  std::optional<fall::FallRobot> fall_robot;
};

/// The robot's fall-controller file read against the world's model; nullopt when there is
/// none, or when it does not read (a strategy that needs it reports that error itself).
std::optional<fall::FallRobot> ReadRobotFile(const Scenario& scenario, const World& world) {
  const RobotSpec& robot = scenario.world.robot;
  const std::string file =
      fall::FallRobotFileFor(robot.fall_controller_file, robot.urdf_path, StandardRobotDirs());
  if (file.empty()) return std::nullopt;
  try {
    return fall::ReadFallRobot(file, world.model());
  } catch (const InputError&) {
    return std::nullopt;
  }
}

/// Resolves names, builds the world and the controller. False (and `result` invalid) when the
/// scene cannot run; `result` keeps the warnings otherwise.
bool Prepare(const LoadedScene& scene, const RunOptions& options, Prepared& p, RunResult& result) {
  p.scenario = *scene.scenario;
  DiagnosticList diags;
  std::vector<Diagnostic> thrown;
  try {
    p.robot = ResolveScenario(p.scenario, diags);
    if (p.robot) {
      SimulationSettings& sim = p.scenario.world.sim;
      sim.wall_timeout_s =
          p.scenario.timeout_s < 0 ? DefaultTimeout(sim.duration_s) : p.scenario.timeout_s;
      p.world = std::make_unique<World>(*p.robot, p.scenario.world);
      p.fall_robot = ReadRobotFile(p.scenario, *p.world);
      if (options.hook) {
        p.hook = options.hook;
      } else {
        p.owned_hook = MakeHook(p.scenario, p.world->model(), options);
        p.hook = p.owned_hook.get();
      }
    }
  } catch (const InputError& e) {
    thrown = e.diagnostics();
  } catch (const std::exception& e) {
    Diagnostic d;
    d.where.file = scene.path;
    d.message = e.what();
    thrown.push_back(std::move(d));
  }
  std::vector<Diagnostic> all = diags.items();
  all.insert(all.end(), thrown.begin(), thrown.end());
  if (!p.robot || !thrown.empty() || diags.has_errors()) {
    if (all.empty()) {
      Diagnostic d;
      d.where.file = scene.path;
      d.message = "cannot load the scenario's robot";
      all.push_back(std::move(d));
    }
    if (p.robot) result.robot = std::move(*p.robot);
    MakeInvalid(result, all);
    return false;
  }
  if (p.fall_robot) result.roles = JointRolesOf(*p.fall_robot, *p.robot);
  result.diagnostics.insert(result.diagnostics.end(), all.begin(), all.end());
  result.messages = Format(result.diagnostics);
  return true;
}

/// The shared start of Check and Simulate: an invalid scene or one that cannot be prepared
/// leaves `result` invalid and returns false.
bool Begin(const LoadedScene& scene, const RunOptions& options, Prepared& p, RunResult& result) {
  result = BaseResult(scene, options);
  if (!scene.ok()) {
    MakeInvalid(result, {});
    return false;
  }
  return Prepare(scene, options, p, result);
}

}  // namespace

RunResult Check(const LoadedScene& scene, const RunOptions& options) {
  RunResult result;
  Prepared p;
  if (!Begin(scene, options, p, result)) return result;
  const std::vector<Diagnostic> warnings =
      StartWarnings(p.scenario, *p.world, p.fall_robot ? &*p.fall_robot : nullptr);
  result.diagnostics.insert(result.diagnostics.end(), warnings.begin(), warnings.end());
  result.messages = Format(result.diagnostics);
  result.report.robot = MakeRobotReport(*p.robot, p.scenario.world.robot);
  p.owned_hook.reset();
  p.world.reset();
  result.robot = std::move(p.robot);
  result.scenario = std::move(p.scenario);
  return result;
}

RunResult Simulate(const LoadedScene& scene, const RunOptions& options) {
  RunResult result;
  Prepared p;
  if (!Begin(scene, options, p, result)) return result;

  result.simulated = true;
  bool stopped = false;
  const auto progress = [&options, &stopped](double t) {
    if (options.progress && !options.progress(t)) stopped = true;
    return !stopped;
  };
  const auto start = std::chrono::steady_clock::now();
  Recording rec;
  try {
    rec = p.world->Run(p.hook, progress);
  } catch (const RuntimeFailure& e) {
    rec.complete = false;
    rec.failure = fmt::format("{} (t = {:.4g} s)", e.what(), e.time_s());
  } catch (const std::exception& e) {
    rec.complete = false;
    rec.failure = e.what();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (rec.wall_time_s <= 0) rec.wall_time_s = wall;

  RunReport& report = result.report;
  report.complete = rec.complete;
  report.failure = rec.failure;
  report.sim_time_s = SimulatedTime(rec);
  report.wall_time_s = rec.wall_time_s;
  report.metrics = ComputeMetrics(rec, MetricOptionsFor(p.scenario));
  report.expectations = EvaluateExpectations(p.scenario, rec, report.metrics, &*p.robot);
  report.robot = MakeRobotReport(*p.robot, p.scenario.world.robot);
  for (const Diagnostic& d : p.robot->warnings) report.notes.push_back(d.message);
  report.notes.insert(report.notes.end(), rec.notes.begin(), rec.notes.end());
  for (const ControllerLog::Event& e : rec.controller.events) report.controller_events.push_back({e.time_s, e.what});

  if (stopped && !rec.complete) {
    result.code = ExitCode::kInterrupted;
    if (report.failure.empty()) report.failure = "interrupted";
    result.messages += fmt::format("{}: interrupted at t = {:.4g} s; outputs marked incomplete\n",
                                   scene.path, report.sim_time_s);
  } else if (!rec.complete) {
    result.code = ExitCode::kRuntimeFailure;
    if (report.failure.empty()) report.failure = "the simulation stopped early";
    result.messages += fmt::format("{}: error: simulation failed at t = {:.4g} s: {}\n", scene.path,
                                   report.sim_time_s, report.failure);
  } else if (!AllPassed(report.expectations)) {
    result.code = ExitCode::kExpectationFailed;
  }

  p.owned_hook.reset();
  p.world.reset();
  result.recording = std::move(rec);
  result.robot = std::move(p.robot);
  result.scenario = std::move(p.scenario);
  return result;
}

}  // namespace ukemi
