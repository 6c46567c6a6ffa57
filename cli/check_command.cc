#include "cli/check_command.h"

#include <cstdio>

#include "cli/exit_status.h"
#include "cli/ordered_parallel.h"
#include "cli/scene_runner.h"
#include "sweep/sweep_outputs.h"
#include "sweep/sweep_plan.h"

namespace ukemi {

namespace {

/// The number of runs of a scene's `vary` lines (0: none).
size_t SweepRuns(const ParsedScene& parsed) {
  if (!parsed.scenario || parsed.scenario->variations.empty()) return 0;
  return SweepPlan(parsed.scenario->variations).runs();
}

/// A sweep's first and last runs checked as well: a `vary` value that only fails with the
/// rest of the scenario (a push start after the end) shows up here, not hours into the sweep.
SceneOutcome CheckSweepEnds(const ParsedScene& parsed, const ParseOptions& options,
                            SceneOutcome base) {
  if (base.code != ExitCode::kOk || SweepRuns(parsed) == 0) return base;
  const SweepPlan plan(parsed.scenario->variations);
  for (size_t run : {size_t{0}, plan.runs() - 1}) {
    ParseOptions o = options;
    for (auto& set : plan.Overrides(run)) o.overrides.push_back(std::move(set));
    SceneOutcome checked = CheckScene(ParseScene(parsed.path, o));
    if (checked.code == ExitCode::kOk) continue;
    RunRecord record;
    for (const Variation& v : plan.variations()) record.keys.push_back(v.key);
    record.values = plan.Values(run);
    checked.messages = parsed.path + ": error: run " + std::to_string(run) + " of the sweep (" +
                       DescribeRunValues(record) + ") is invalid:\n" + checked.messages;
    return checked;
  }
  return base;
}

}  // namespace

ExitCode CheckCommand(const CommandOptions& options) {
  std::string error;
  const std::optional<ParseOptions> parse = MakeParseOptions(options, error);
  if (!parse) {
    PrintUsageError(error);
    return ExitCode::kInvalidInput;
  }
  std::vector<ParsedScene> parsed;
  for (const std::string& path : options.scenes) parsed.push_back(ParseScene(path, *parse));
  std::vector<SceneOutcome> outcomes(parsed.size());
  ExitCode code = ExitCode::kOk;
  RunOrdered(
      parsed.size(), options.jobs,
      [&](size_t i) { outcomes[i] = CheckSweepEnds(parsed[i], *parse, CheckScene(parsed[i])); },
      [&](size_t i) {
        const SceneOutcome& o = outcomes[i];
        code = WorseExitCode(code, o.code);
        PrintToStderr(o.messages);
        const size_t runs = SweepRuns(parsed[i]);
        const std::string sweep = runs ? ", " + std::to_string(runs) + " runs" : "";
        if (o.code == ExitCode::kOk && !options.quiet)
          std::printf("ok: %s (%s, strategy %s%s)\n", o.report.file.c_str(),
                      o.report.scenario.c_str(), o.report.strategy.c_str(), sweep.c_str());
        std::fflush(stdout);
      });
  return code;
}

}  // namespace ukemi
