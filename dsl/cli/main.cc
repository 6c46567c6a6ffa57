// The `ukemi` tool (docs/cli.md): run, check and compare scenario files.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "controller/strategies.h"
#include "dsl/cli/check_command.h"
#include "dsl/cli/command_options.h"
#include "dsl/cli/compare_command.h"
#include "dsl/cli/run_command.h"

namespace {

std::string StrategiesHelp() {
  std::string text = "Strategies:\n";
  for (const std::string& s : ukemi::KnownStrategies())
    text += "  " + ukemi::DescribeStrategy(s) + "\n";
  return text;
}

void AddCommon(CLI::App& cmd, ukemi::CommandOptions& o) {
  cmd.add_option("--set", o.sets, "Override a scenario setting after reading the file")
      ->type_name("KEY=VALUE")
      ->take_all();
  cmd.add_flag("-q,--quiet", o.quiet, "No progress bar; tables only for failures");
  cmd.add_option("-j,--jobs", o.jobs, "Scenes (or strategies) simulated in parallel")
      ->check(CLI::PositiveNumber)
      ->default_val(1);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ukemi: simulate humanoid falls from scenario files and check expectations"};
  app.require_subcommand(1);
  app.footer(StrategiesHelp() +
             "Exit codes: 0 all expectations held, 1 an expectation failed, 2 invalid input,\n"
             "3 runtime failure, 130 interrupted. See docs/cli.md and docs/outputs.md.");
  ukemi::CommandOptions run, check, compare;

  CLI::App* run_cmd = app.add_subcommand("run", "Simulate, check expectations, write outputs");
  run_cmd->add_option("scenes", run.scenes, "Scenario files")->required()->type_name("SCENE");
  run_cmd->add_option("-o,--out", run.out, "Output folder (default results/<scenario>/)");
  run_cmd->add_option("-s,--strategy", run.strategy, "Replace the scenario's controller strategy");
  run_cmd->add_option("--video", run.video, "Render an MP4 of the run")->type_name("FILE.mp4");
  run_cmd->add_option("--snapshot", run.snapshots, "Render a PNG at this time into the output folder")
      ->type_name("T");
  run_cmd->add_option("--junit", run.junit, "Write one JUnit XML file for all scenes")
      ->type_name("FILE");
  AddCommon(*run_cmd, run);

  CLI::App* check_cmd = app.add_subcommand("check", "Parse and validate without simulating");
  check_cmd->add_option("scenes", check.scenes, "Scenario files")->required()->type_name("SCENE");
  check_cmd->add_option("-s,--strategy", check.strategy, "Replace the scenario's strategy");
  AddCommon(*check_cmd, check);

  CLI::App* compare_cmd =
      app.add_subcommand("compare", "Run one scenario under several strategies, side by side");
  compare_cmd->add_option("scene", compare.scenes, "Scenario file")->required()->expected(1)
      ->type_name("SCENE");
  compare_cmd->add_option("--strategies", compare.strategies, "Comma-separated strategies")
      ->required()
      ->delimiter(',')
      ->type_name("a,b,...");
  compare_cmd->add_option("-o,--out", compare.out, "Output folder (default results/<scenario>/)");
  compare_cmd->add_option("--video", compare.video, "Render the runs side by side into an MP4")
      ->type_name("FILE.mp4");
  AddCommon(*compare_cmd, compare);

  if (argc > 1 && argv[1][0] != '-' && std::string(argv[1]) != "run" &&
      std::string(argv[1]) != "check" && std::string(argv[1]) != "compare") {
    std::fprintf(stderr,
                 "ukemi: error: unknown command '%s' (commands: run, check, compare)\n"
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
  std::fflush(stdout);
  return static_cast<int>(code);
}
