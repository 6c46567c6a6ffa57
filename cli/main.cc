// The `ukemi` tool (docs/cli.md): run, check, compare and sweep scenario files; merge sweeps.
#include <CLI/CLI.hpp>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

#include "cli/check_command.h"
#include "cli/command_options.h"
#include "cli/compare_command.h"
#include "cli/gains1d_command.h"
#include "cli/interrupt.h"
#include "cli/merge_command.h"
#include "cli/robot_command.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"
#include "ukemi/exit_code.h"
#include "ukemi/strategies.h"

namespace {

std::string StrategiesHelp() {
  std::string text = "Strategies:\n";
  for (const std::string& s : ukemi::StrategyNames())
    text += "  " + ukemi::StrategyDescription(s) + "\n";
  return text;
}

/// A CLI11 check: a whole number from `min` to `max` (CheckWholeNumber).
std::function<std::string(const std::string&)> WholeNumber(const std::string& flag, long long min,
                                                           unsigned long long max) {
  return [=](const std::string& text) { return ukemi::CheckWholeNumber(flag, text, min, max); };
}

/// Every usage error as "ukemi: error: MESSAGE", like the commands' own (PrintUsageError).
/// CLI11 puts the flag's name before a check's message ("--jobs: --jobs must be >= 1, got 0");
/// ours name it already, so the prefix goes.
std::string UsageFailure(const CLI::App*, const CLI::Error& e) {
  std::string text = e.what();
  const size_t colon = text.find(": ");
  if (colon != std::string::npos && colon > 0 &&
      text.compare(colon + 2, colon + 1, text.substr(0, colon) + " ") == 0)
    text.erase(0, colon + 2);
  return "ukemi: error: " + text + "\nRun with --help for more information.\n";
}

void AddCommon(CLI::App& cmd, ukemi::CommandOptions& o) {
  cmd.add_option("--set", o.sets, "Override a scenario setting after reading the file")
      ->type_name("KEY=VALUE")
      ->take_all();
  cmd.add_flag("-q,--quiet", o.quiet, "No progress bar; tables only for failures");
  cmd.add_option("-j,--jobs", o.jobs, "Scenes (or strategies) simulated in parallel")
      ->check(WholeNumber("--jobs", 1, INT_MAX), "POSITIVE")
      ->default_val(1);
  cmd.add_option("--vary", o.variations, "Add a sweep dimension: 'KEY from A to B step S'")
      ->type_name("'KEY ...'");
  cmd.add_option("--max-runs", o.max_runs, "Allow a sweep of more runs than 1000000")
      ->check(WholeNumber("--max-runs", 1, UINT64_MAX), "POSITIVE")
      ->type_name("N");
  cmd.add_option("--timeout", o.timeout,
                 "End a run still going after T of wall time (default 60 s + 60 s per simulated "
                 "second; 0: never)")
      ->check(
          [](const std::string& text) {
            return ukemi::ParseTimeArgument(text)
                       ? std::string()
                       : "--timeout must be a time >= 0 (\"90s\", \"500ms\"; 0: none), got '" +
                             text + "'";
          },
          "TIME")
      ->type_name("T");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ukemi: simulate humanoid falls from scenario files and check expectations"};
  app.require_subcommand(1);
  app.failure_message(UsageFailure);
  app.footer(StrategiesHelp() +
             "Exit codes: 0 all expectations held, 1 an expectation failed, 2 invalid input,\n"
             "3 runtime failure, 128 + signal interrupted (130 Ctrl-C, 143 SIGTERM, 129 SIGHUP).\n"
             "See docs/cli.md and docs/outputs.md.");
  ukemi::CommandOptions run, check, compare, sweep, merge;

  CLI::App* run_cmd = app.add_subcommand("run", "Simulate, check expectations, write outputs");
  run_cmd->add_option("scenes", run.scenes, "Scenario files")->required()->type_name("SCENE");
  run_cmd->add_option("-o,--out", run.out, "Output folder (default results/<scenario>/)");
  run_cmd->add_option("-s,--strategy", run.strategy, "Replace the scenario's controller strategy");
  run_cmd->add_option("--video", run.video, "Render an MP4 of the run")->type_name("FILE.mp4");
  run_cmd->add_option("--snapshot", run.snapshots, "Render a PNG at this time into the output folder")
      ->type_name("T");
  run_cmd->add_option("--junit", run.junit, "Write one JUnit XML file for all scenes")
      ->type_name("FILE");
  run_cmd->add_flag("--plots", run.plots, "Write PNG plots into the output folder (docs/plots.md)");
  run_cmd->add_flag("--report", run.report,
                    "Write report.html, an offline page with verdicts, plots and a 3D replay");
  AddCommon(*run_cmd, run);

  CLI::App* check_cmd = app.add_subcommand("check", "Parse and validate without simulating");
  check_cmd->add_option("scenes", check.scenes, "Scenario files")->required()->type_name("SCENE");
  check_cmd->add_option("-s,--strategy", check.strategy, "Replace the scenario's strategy");
  check_cmd->add_flag("--strict", check.strict, "Warnings are errors (exit 2)");
  AddCommon(*check_cmd, check);

  CLI::App* compare_cmd =
      app.add_subcommand("compare", "Run one scenario under several strategies, side by side");
  compare_cmd->add_option("scene", compare.scenes, "Scenario file")->required()->expected(1)
      ->type_name("SCENE");
  compare_cmd->add_option("--strategies", compare.strategies, "Comma-separated strategies")
      ->required()
      ->type_name("a,b,...");
  compare_cmd->add_option("-o,--out", compare.out, "Output folder (default results/<scenario>/)");
  compare_cmd->add_option("--video", compare.video, "Render the runs side by side into an MP4")
      ->type_name("FILE.mp4");
  compare_cmd->add_flag("--plots", compare.plots,
                        "Write PNG plots overlaying the strategies (docs/plots.md)");
  compare_cmd->add_flag("--report", compare.report,
                        "Write report.html: the strategies side by side, replays synchronised");
  AddCommon(*compare_cmd, compare);

  CLI::App* sweep_cmd =
      app.add_subcommand("sweep", "Run every variation of a scenario's vary lines");
  sweep_cmd->add_option("scene", sweep.scenes, "Scenario file")->required()->expected(1)
      ->type_name("SCENE");
  sweep_cmd->add_option("-o,--out", sweep.out, "Output folder (default results/<scenario>/)");
  sweep_cmd->add_option("-s,--strategy", sweep.strategy, "Replace the scenario's strategy");
  sweep_cmd->add_option("--shard", sweep.shard, "Run only the K-th of N slices (0 <= K < N)")
      ->type_name("K/N");
  sweep_cmd->add_flag("--no-timeseries", sweep.no_timeseries,
                      "Keep no timeseries.csv per run (about 2 MB per simulated second each)");
  sweep_cmd->add_option("--metric", sweep.metric, "Metric of the map (default imu_peak_mps2)");
  sweep_cmd->add_flag("--report", sweep.report,
                      "Write report.html: the map (polar for direction x magnitude), cells linked "
                      "to the runs");
  AddCommon(*sweep_cmd, sweep);

  CLI::App* merge_cmd =
      app.add_subcommand("merge", "Combine the shards of one sweep into sweep.csv and maps");
  merge_cmd->add_option("dirs", merge.scenes, "Sweep output folders")->required()
      ->type_name("DIR");
  merge_cmd->add_option("-o,--out", merge.out, "Where to write (default the first DIR)");
  merge_cmd->add_option("--metric", merge.metric, "Metric of the map (default imu_peak_mps2)");
  merge_cmd->add_flag("--report", merge.report, "Write report.html: the map as a page");
  merge_cmd->add_flag("-q,--quiet", merge.quiet, "Do not list the files written");

  ukemi::Gains1dProblem gains1d;
  CLI::App* gains1d_cmd = ukemi::AddGains1dCommand(app, gains1d);

  ukemi::RobotInitOptions robot_init;
  CLI::App* robot_init_cmd = ukemi::AddRobotInitCommand(app, robot_init);

  const std::string command = argc > 1 ? argv[1] : "";
  if (argc > 1 && argv[1][0] != '-' && command != "run" && command != "check" &&
      command != "compare" && command != "sweep" && command != "merge" && command != "gains1d" &&
      command != "robot") {
    std::fprintf(stderr,
                 "ukemi: error: unknown command '%s' (commands: run, check, compare, sweep, "
                 "merge, gains1d, robot)\n"
                 "Run with --help for more information.\n",
                 argv[1]);
    return static_cast<int>(ukemi::ExitCode::kInvalidInput);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(ukemi::ExitCode::kInvalidInput);
  }
  ukemi::ExitCode code = ukemi::ExitCode::kInvalidInput;
  if (*run_cmd) code = ukemi::RunCommand(run);
  else if (*check_cmd) code = ukemi::CheckCommand(check);
  else if (*compare_cmd) code = ukemi::CompareCommand(compare);
  else if (*sweep_cmd) code = ukemi::SweepCommand(sweep);
  else if (*merge_cmd) code = ukemi::MergeCommand(merge);
  else if (*gains1d_cmd) code = ukemi::Gains1dCommand(gains1d);
  else if (*robot_init_cmd)
    code = ukemi::RobotInitCommand(robot_init);
  std::fflush(stdout);
  // Interrupted: 128 + the signal, as a shell reports a process the signal ended (130 for
  // Ctrl-C, 143 for SIGTERM, 129 for SIGHUP), with the outputs written and marked incomplete.
  if (code == ukemi::ExitCode::kInterrupted && ukemi::InterruptSignal() != 0)
    return 128 + ukemi::InterruptSignal();
  return static_cast<int>(code);
}
