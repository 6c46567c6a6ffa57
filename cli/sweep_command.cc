#include "cli/sweep_command.h"

#include <fmt/format.h>

#include <cstdio>

#include "cli/interrupt.h"
#include "cli/merge_command.h"
#include "cli/status_line.h"
#include "ukemi/sweep.h"
#include "ukemi/sweep_merge.h"

namespace ukemi {

ExitCode SweepCommand(const CommandOptions& options) {
  std::string error;
  const std::optional<LoadOptions> load = MakeLoadOptions(options, error);
  if (!load) {
    PrintUsageError(error);
    return ExitCode::kInvalidInput;
  }
  if (const std::string bad = CheckMapMetric(options.metric); !bad.empty()) {
    PrintUsageError(bad);
    return ExitCode::kInvalidInput;
  }
  SweepOptions sweep;
  sweep.load = *load;
  sweep.out_dir = options.out;
  sweep.timeseries = !options.no_timeseries;
  sweep.jobs = options.jobs;
  if (!options.shard.empty()) {
    const std::optional<SweepShard> s = ParseShard(options.shard);
    if (!s) {
      PrintUsageError("--shard expects K/N with 0 <= K < N (e.g. 3/100), got '" + options.shard +
                      "'");
      return ExitCode::kInvalidInput;
    }
    sweep.shard = *s;
  }
  const SweepState state = PrepareSweep(options.scenes.front(), sweep);
  PrintToStderr(state.messages);
  if (!state.error.empty()) PrintUsageError(state.error);
  if (state.code != ExitCode::kOk) return state.code;
  const SweepShard& shard = state.shard;
  if (!options.quiet)
    std::printf(
        "sweep '%s': %zu runs%s, %zu in this shard%s, %zu to run on %d thread%s\n",
        state.scenario.c_str(), state.runs,
        shard.count > 1 ? fmt::format(" (shard {}/{})", shard.index, shard.count).c_str() : "",
        state.in_shard,
        state.finished_before ? fmt::format(" ({} finished before)", state.finished_before).c_str()
                              : "",
        state.todo.size(), options.jobs, options.jobs == 1 ? "" : "s");
  std::fflush(stdout);

  InstallInterruptHandler();
  StatusLine status(!options.quiet && StatusLine::StderrIsTerminal());
  status.CountRuns(state.in_shard, state.finished_before);
  sweep.observer = &status;
  const SweepStatus done = RunSweep(state, sweep, [&status](const SweepRunOutcome& r) {
    if (!r.ran || r.code == ExitCode::kInterrupted) return;
    status.RunFinished(r.code != ExitCode::kOk);
    if (!r.message.empty()) status.PrintAbove([&] { PrintToStderr(r.message); });
  });
  status.Close();
  if (!done.messages.empty()) PrintToStderr("ukemi: " + done.messages);
  if (InterruptRequested() || !done.complete()) {
    PrintToStderr(fmt::format(
        "interrupted: {} of {} runs finished (kept in {}/runs); run the same command again to "
        "resume\n",
        done.finished, state.in_shard, state.out_dir));
    return ExitCode::kInterrupted;
  }
  if (shard.count > 1) {
    if (!options.quiet)
      std::printf(
          "shard %zu/%zu: %zu runs, %zu failed; merge the shards with: ukemi merge %s ...\n",
          shard.index, shard.count, state.in_shard, done.failed, state.out_dir.c_str());
    return done.code;
  }
  return WorseExitCode(done.code, MergeAndPrint({state.out_dir}, state.out_dir, options.metric,
                                                options.quiet, options.report));
}

}  // namespace ukemi
