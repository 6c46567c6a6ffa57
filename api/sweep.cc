#include "ukemi/sweep.h"

#include <fmt/format.h>
#include <unistd.h>

#include <charconv>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <utility>

#include "api/run_and_write.h"
#include "report/atomic_write.h"
#include "sweep/run_record.h"
#include "sweep/shard.h"
#include "sweep/sweep_outputs.h"
#include "sweep/sweep_plan.h"
#include "ukemi/check_scene.h"
#include "ukemi/exit_code.h"
#include "ukemi/out_dirs.h"
#include "ukemi/parallel.h"

namespace ukemi {
namespace fs = std::filesystem;

namespace {

Shard ToShard(const SweepShard& s) { return Shard{s.index, s.count}; }

/// LoadOptions::sets as the (key, value) pairs the parser receives (split at the first '=').
std::vector<std::pair<std::string, std::string>> SetPairs(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const std::string& set : sets) {
    const size_t eq = set.find('=');
    if (eq != std::string::npos) pairs.emplace_back(set.substr(0, eq), set.substr(eq + 1));
  }
  return pairs;
}

/// The record of run `index` with everything but its outcome.
RunRecord BaseRecord(const SweepPlan& plan, const SweepState& state, size_t index) {
  RunRecord r;
  r.sweep_id = state.id;
  r.scenario = state.scenario;
  r.index = index;
  r.runs = plan.runs();
  for (const Variation& v : plan.variations()) {
    r.keys.push_back(v.key);
    r.units.push_back(v.unit);
  }
  r.values = plan.Values(index);
  return r;
}

SweepRunOutcome RunOne(const SweepState& state, const SweepOptions& options, const SweepPlan& plan,
                       size_t index) {
  RunRecord record = BaseRecord(plan, state, index);
  const std::string dir = (fs::path(state.out_dir) / "runs" / std::to_string(index)).string();
  LoadOptions load = options.load;
  for (const auto& [key, value] : plan.Overrides(index)) load.sets.push_back(key + "=" + value);
  const LoadedScene scene = LoadScene(state.scene_path, load);
  SweepRunOutcome result;
  result.index = index;
  result.ran = true;
  const std::string label = fmt::format("run {} ({})", index, DescribeRunValues(record));
  if (!scene.ok()) {
    // A folder with only its run.json, moved into place whole like every run's folder.
    const std::string diagnostics = scene.FormatDiagnostics();
    record.exit_code = static_cast<int>(ExitCode::kInvalidInput);
    record.messages = diagnostics;
    result.message = label + ": invalid scenario:\n" + diagnostics;
    result.code = ExitCode::kInvalidInput;
    std::string error = RunFolderProblem(dir);
    if (error.empty()) {
      try {
        StagedFolder stage(dir, false);
        try {
          WriteRunRecord((fs::path(stage.path()) / "run.json").string(), record);
          stage.Commit();
        } catch (const std::exception& e) {
          error = stage.Shown(e.what());
        }
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    if (!error.empty()) {
      result.message += fmt::format("{}: error: cannot write run.json: {}\n", label, error);
      result.code = ExitCode::kRuntimeFailure;
    }
    return result;
  }
  OutputOptions outputs;
  outputs.out_dir = dir;
  outputs.timeseries = options.timeseries;
  RunFolderExtras extras;
  extras.remove_stale = false;  // PrepareSweep did, for runs/ as a whole.
  extras.files = [&record](const RunResult& run) {
    std::vector<std::pair<std::string, std::string>> files;
    if (run.code == ExitCode::kInterrupted) return files;  // Not finished: run again on resume.
    RunRecord r = record;
    r.exit_code = static_cast<int>(run.code);
    r.passed = run.code == ExitCode::kOk;
    r.messages = run.messages;
    files.emplace_back("run.json", RunRecordJson(r));
    return files;
  };
  std::string written;
  const RunResult run = SimulateAndWrite(scene, options.observer, index, outputs, written, extras);
  result.code = run.code;
  if (run.code == ExitCode::kInterrupted) return result;
  if (run.code == ExitCode::kExpectationFailed) {
    int failed = 0;
    for (const ExpectationResult& e : run.report.expectations) failed += e.passed ? 0 : 1;
    result.message = fmt::format("{}: FAILED {} of {} expectations\n", label, failed,
                                 run.report.expectations.size());
  } else if (run.code != ExitCode::kOk) {
    result.message = label + ": " + run.messages;
  }
  return result;
}

/// Removes the temporaries of this shard's run folders (runs/<i>.tmp.<pid>...) left by dead
/// processes: one reading of runs/ instead of one per run.
void RemoveStaleRunFolders(const SweepState& state) {
  const fs::path runs = fs::path(state.out_dir) / "runs";
  const Shard shard = ToShard(state.shard);
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(runs, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    long pid = 0;
    const size_t dot = name.find('.');
    if (!IsTemporaryName(name, pid) || dot == 0 || dot == std::string::npos) continue;
    size_t index = 0;
    const auto parsed = std::from_chars(name.data(), name.data() + dot, index);
    if (parsed.ec != std::errc() || parsed.ptr != name.data() + dot || !shard.Holds(index))
      continue;
    if (ProcessIsAlive(pid) && pid != static_cast<long>(::getpid())) continue;
    stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

void WriteShardStatus(const SweepState& state, const SweepStatus& status) {
  const Shard shard = ToShard(state.shard);
  nlohmann::ordered_json j;
  j["sweep_id"] = state.id;
  j["scenario"] = state.scenario;
  j["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  j["runs"] = state.runs;
  j["runs_in_shard"] = state.in_shard;
  j["finished"] = status.finished;
  j["failed"] = status.failed;
  j["complete"] = status.complete();
  WriteFileAtomically((fs::path(state.out_dir) / ("shard-" + shard.Name() + ".json")).string(),
                      j.dump(2) + "\n");
}

}  // namespace

std::optional<SweepShard> ParseShard(const std::string& text) {
  const std::optional<Shard> s = Shard::Parse(text);
  if (!s) return std::nullopt;
  return SweepShard{s->index, s->count};
}

size_t SweepRuns(const LoadedScene& scene) {
  if (!scene.scenario || scene.scenario->variations.empty()) return 0;
  return SweepPlan(scene.scenario->variations).runs();
}

SweepState PrepareSweep(const std::string& scene_path, const SweepOptions& options) {
  SweepState state;
  state.scene_path = scene_path;
  state.shard = options.shard;
  const LoadedScene base = LoadScene(scene_path, options.load);
  state.messages = base.FormatDiagnostics();
  if (!base.scenario) {
    state.code = ExitCode::kInvalidInput;
    return state;
  }
  if (base.scenario->variations.empty()) {
    state.messages += scene_path +
                      ": error: nothing to sweep: the scenario has no 'vary' line\n"
                      "  hint: add one (vary push.1.start from 0.2 s to 0.6 s step 0.1 s), or "
                      "give --vary\n";
    state.code = ExitCode::kInvalidInput;
    return state;
  }
  // What `ukemi check` refuses (the robot's names and posture, the world, the controller, the
  // sweep's first and last runs) is refused before any run folder is made.
  if (const SceneCheck check = CheckScene(scene_path, options.load);
      check.result.code != ExitCode::kOk) {
    state.messages = check.result.messages;
    state.code = ExitCode::kInvalidInput;
    return state;
  }
  state.variations = base.scenario->variations;
  const SweepPlan plan(state.variations);
  state.scenario = base.scenario->name;
  state.runs = plan.runs();
  state.id =
      plan.Id(state.scenario, SetPairs(options.load.sets), base.scenario->controller.strategy);
  state.out_dir = options.out_dir.empty() ? DefaultOutDir(state.scenario) : options.out_dir;

  // The folder is claimed before anything is simulated (and before its runs are read): an
  // unwritable folder fails at once, and a second process cannot run the same shard into it.
  const Shard shard = ToShard(options.shard);
  std::string claim_error;
  state.claim = ClaimOutputFolder(state.out_dir, "shard-" + shard.Name(), claim_error);
  if (!state.claim) {
    state.messages += "error: cannot write the outputs: " + claim_error + "\n";
    state.code = ExitCode::kRuntimeFailure;
    return state;
  }
  RemoveStaleRunFolders(state);

  // This shard's runs; those an earlier invocation finished conclusively are kept.
  for (size_t i = 0; i < plan.runs(); ++i) {
    if (!shard.Holds(i)) continue;
    ++state.in_shard;
    const fs::path record = fs::path(state.out_dir) / "runs" / std::to_string(i) / "run.json";
    std::error_code ec;
    if (!fs::exists(record, ec)) {
      state.todo.push_back(i);
      continue;
    }
    std::string error;
    const std::optional<RunRecord> r = ReadRunRecord(record.string(), error);
    if (r && r->sweep_id != state.id) {
      state.error = fmt::format(
          "{} holds a run of another sweep ('{}', id {}; this one is {}): give another --out, "
          "or remove that folder",
          state.out_dir, r->scenario, r->sweep_id, state.id);
      state.code = ExitCode::kInvalidInput;
      return state;
    }
    if (r && r->conclusive()) {
      ++state.finished_before;
      state.failed_before += r->passed ? 0 : 1;
      state.code_before = WorseExitCode(state.code_before, static_cast<ExitCode>(r->exit_code));
    } else {
      state.todo.push_back(i);
    }
  }
  return state;
}

SweepStatus RunSweep(const SweepState& state, const SweepOptions& options,
                     const std::function<void(const SweepRunOutcome&)>& on_run) {
  SweepStatus status;
  status.code = state.code_before;
  status.finished = state.finished_before;
  status.failed = state.failed_before;
  status.in_shard = state.in_shard;
  const SweepPlan plan(state.variations);
  std::vector<SweepRunOutcome> results(state.todo.size());
  if (options.observer) options.observer->RunsPlanned(state.todo.size());
  RunInOrder(
      state.todo.size(), options.jobs,
      [&](size_t k) {
        results[k].index = state.todo[k];
        if (options.observer && options.observer->StopRequested()) return;
        results[k] = RunOne(state, options, plan, state.todo[k]);
      },
      [&](size_t k) {
        const SweepRunOutcome& r = results[k];
        if (r.ran) {
          status.code = WorseExitCode(status.code, r.code);
          if (r.code != ExitCode::kInterrupted) {
            ++status.finished;
            status.failed += r.code == ExitCode::kOk ? 0 : 1;
          }
        }
        if (on_run) on_run(r);
      });
  try {
    WriteShardStatus(state, status);
  } catch (const std::exception& e) {
    status.messages = fmt::format("error: cannot write the shard status: {}\n", e.what());
    status.code = WorseExitCode(status.code, ExitCode::kRuntimeFailure);
  }
  return status;
}

}  // namespace ukemi
