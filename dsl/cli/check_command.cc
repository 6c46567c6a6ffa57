#include "dsl/cli/check_command.h"

#include <cstdio>

#include "dsl/cli/exit_status.h"
#include "dsl/cli/ordered_parallel.h"
#include "dsl/cli/scene_runner.h"

namespace ukemi {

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
      parsed.size(), options.jobs, [&](size_t i) { outcomes[i] = CheckScene(parsed[i]); },
      [&](size_t i) {
        const SceneOutcome& o = outcomes[i];
        code = WorseExitCode(code, o.code);
        PrintToStderr(o.messages);
        if (o.code == ExitCode::kOk && !options.quiet)
          std::printf("ok: %s (%s, strategy %s)\n", o.report.file.c_str(),
                      o.report.scenario.c_str(), o.report.strategy.c_str());
        std::fflush(stdout);
      });
  return code;
}

}  // namespace ukemi
