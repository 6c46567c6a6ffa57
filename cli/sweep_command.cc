#include "cli/sweep_command.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/exit_status.h"
#include "cli/interrupt.h"
#include "cli/merge_command.h"
#include "cli/ordered_parallel.h"
#include "cli/progress_bar.h"
#include "cli/scene_runner.h"
#include "cli/sweep_progress.h"
#include "report/atomic_write.h"
#include "report/slug.h"
#include "sweep/run_record.h"
#include "sweep/shard.h"
#include "sweep/sweep_outputs.h"
#include "sweep/sweep_plan.h"

namespace ukemi {

namespace fs = std::filesystem;

namespace {

struct RunResult {
  ExitCode code = ExitCode::kOk;
  bool ran = false;  ///< false: skipped after Ctrl-C.
  std::string line;  ///< What to print about it (failures only).
};

/// The record of run `index` with everything but its outcome.
RunRecord BaseRecord(const SweepPlan& plan, const std::string& id, const std::string& scenario,
                     size_t index) {
  RunRecord r;
  r.sweep_id = id;
  r.scenario = scenario;
  r.index = index;
  r.runs = plan.runs();
  for (const Variation& v : plan.variations()) {
    r.keys.push_back(v.key);
    r.units.push_back(v.unit);
  }
  r.values = plan.Values(index);
  return r;
}

RunResult RunOne(const std::string& scene, const ParseOptions& base, const SweepPlan& plan,
                 RunRecord record, const std::string& dir, bool timeseries, ProgressBar& silent) {
  ParseOptions options = base;
  for (auto& set : plan.Overrides(record.index)) options.overrides.push_back(std::move(set));
  const ParsedScene parsed = ParseScene(scene, options);
  RunResult result;
  result.ran = true;
  const std::string label = fmt::format("run {} ({})", record.index, DescribeRunValues(record));
  if (!parsed.scenario) {
    record.exit_code = static_cast<int>(ExitCode::kInvalidInput);
    record.messages = parsed.diagnostics;
    result.line = label + ": invalid scenario:\n" + parsed.diagnostics;
  } else {
    SceneRunSettings settings;
    settings.out_dir = dir;
    const SceneOutcome outcome = RunScene(parsed, settings, silent);
    std::error_code ec;
    if (!timeseries) fs::remove(fs::path(dir) / "timeseries.csv", ec);  // --no-timeseries
    record.exit_code = static_cast<int>(outcome.code);
    record.passed = outcome.code == ExitCode::kOk;
    record.messages = outcome.messages;
    if (outcome.code == ExitCode::kInterrupted) {
      result.code = outcome.code;
      return result;  // Not finished: no record, a resumed sweep runs it again.
    }
    if (outcome.code == ExitCode::kExpectationFailed) {
      int failed = 0;
      for (const ExpectationResult& e : outcome.report.expectations) failed += e.passed ? 0 : 1;
      result.line = fmt::format("{}: FAILED {} of {} expectations\n", label, failed,
                                outcome.report.expectations.size());
    } else if (outcome.code != ExitCode::kOk) {
      result.line = label + ": " + outcome.messages;
    }
  }
  result.code = static_cast<ExitCode>(record.exit_code);
  try {
    WriteRunRecord((fs::path(dir) / "run.json").string(), record);
  } catch (const std::exception& e) {
    result.line += fmt::format("{}: error: cannot write run.json: {}\n", label, e.what());
    result.code = ExitCode::kRuntimeFailure;
  }
  return result;
}

void WriteShardStatus(const std::string& out, const Shard& shard, const std::string& id,
                      const std::string& scenario, size_t runs, size_t in_shard, size_t finished,
                      size_t failed) {
  nlohmann::ordered_json j;
  j["sweep_id"] = id;
  j["scenario"] = scenario;
  j["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  j["runs"] = runs;
  j["runs_in_shard"] = in_shard;
  j["finished"] = finished;
  j["failed"] = failed;
  j["complete"] = finished == in_shard;
  WriteFileAtomically((fs::path(out) / ("shard-" + shard.Name() + ".json")).string(),
                      j.dump(2) + "\n");
}

}  // namespace

ExitCode SweepCommand(const CommandOptions& options) {
  std::string error;
  const std::optional<ParseOptions> parse = MakeParseOptions(options, error);
  if (!parse) {
    PrintUsageError(error);
    return ExitCode::kInvalidInput;
  }
  Shard shard;
  if (!options.shard.empty()) {
    const std::optional<Shard> s = Shard::Parse(options.shard);
    if (!s) {
      PrintUsageError("--shard expects K/N with 0 <= K < N (e.g. 3/100), got '" + options.shard +
                      "'");
      return ExitCode::kInvalidInput;
    }
    shard = *s;
  }
  const std::string& scene = options.scenes.front();
  const ParsedScene base = ParseScene(scene, *parse);
  PrintToStderr(base.diagnostics);
  if (!base.scenario) return ExitCode::kInvalidInput;
  if (base.scenario->variations.empty()) {
    PrintToStderr(scene +
                  ": error: nothing to sweep: the scenario has no 'vary' line\n"
                  "  hint: add one (vary push.1.start from 0.2 s to 0.6 s step 0.1 s), or "
                  "give --vary\n");
    return ExitCode::kInvalidInput;
  }
  const SweepPlan plan(base.scenario->variations);
  const std::string name = base.scenario->name;
  const std::string id = plan.Id(name, parse->overrides, base.scenario->controller.strategy);
  const std::string out =
      options.out.empty() ? (fs::path("results") / Slugify(name)).string() : options.out;

  // This shard's runs; those an earlier invocation finished are kept.
  std::vector<size_t> todo;
  size_t in_shard = 0, already = 0, failed = 0;
  ExitCode code = ExitCode::kOk;
  for (size_t i = 0; i < plan.runs(); ++i) {
    if (!shard.Holds(i)) continue;
    ++in_shard;
    const fs::path record = fs::path(out) / "runs" / std::to_string(i) / "run.json";
    std::error_code ec;
    if (!fs::exists(record, ec)) {
      todo.push_back(i);
      continue;
    }
    const std::optional<RunRecord> r = ReadRunRecord(record.string(), error);
    if (r && r->sweep_id != id) {
      PrintUsageError(fmt::format(
          "{} holds a run of another sweep ('{}', id {}; this one is {}): give another --out, "
          "or remove that folder",
          out, r->scenario, r->sweep_id, id));
      return ExitCode::kInvalidInput;
    }
    if (r && r->finished()) {
      ++already;
      failed += r->passed ? 0 : 1;
      code = WorseExitCode(code, static_cast<ExitCode>(r->exit_code));
    } else {
      todo.push_back(i);
    }
  }
  if (!options.quiet)
    std::printf(
        "sweep '%s': %zu runs%s, %zu in this shard%s, %zu to run on %d thread%s\n", name.c_str(),
        plan.runs(),
        shard.count > 1 ? fmt::format(" (shard {}/{})", shard.index, shard.count).c_str() : "",
        in_shard, already ? fmt::format(" ({} finished before)", already).c_str() : "", todo.size(),
        options.jobs, options.jobs == 1 ? "" : "s");
  std::fflush(stdout);

  InstallInterruptHandler();
  ProgressBar silent(false, 0);
  SweepProgress progress(!options.quiet && ProgressBar::StderrIsTerminal(), in_shard, already);
  std::vector<RunResult> results(todo.size());
  size_t finished = already;
  RunOrdered(
      todo.size(), options.jobs,
      [&](size_t k) {
        if (InterruptRequested()) return;
        const size_t i = todo[k];
        const std::string dir = (fs::path(out) / "runs" / std::to_string(i)).string();
        results[k] = RunOne(scene, *parse, plan, BaseRecord(plan, id, name, i), dir,
                            !options.no_timeseries, silent);
      },
      [&](size_t k) {
        const RunResult& r = results[k];
        if (!r.ran) return;
        code = WorseExitCode(code, r.code);
        if (r.code == ExitCode::kInterrupted) return;
        ++finished;
        failed += r.code == ExitCode::kOk ? 0 : 1;
        progress.RunFinished(r.code != ExitCode::kOk);
        if (!r.line.empty()) progress.PrintAbove([&] { PrintToStderr(r.line); });
      });
  progress.Close();
  try {
    WriteShardStatus(out, shard, id, name, plan.runs(), in_shard, finished, failed);
  } catch (const std::exception& e) {
    PrintToStderr(fmt::format("ukemi: error: cannot write the shard status: {}\n", e.what()));
    code = WorseExitCode(code, ExitCode::kRuntimeFailure);
  }
  if (InterruptRequested() || finished < in_shard) {
    PrintToStderr(fmt::format(
        "interrupted: {} of {} runs finished (kept in {}/runs); run the same command again to "
        "resume\n",
        finished, in_shard, out));
    return ExitCode::kInterrupted;
  }
  if (shard.count > 1) {
    if (!options.quiet)
      std::printf(
          "shard %zu/%zu: %zu runs, %zu failed; merge the shards with: ukemi merge %s ...\n",
          shard.index, shard.count, in_shard, failed, out.c_str());
    return code;
  }
  return WorseExitCode(code, MergeSweep({out}, out, options.metric, options.quiet));
}

}  // namespace ukemi
