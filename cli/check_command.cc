#include "cli/check_command.h"

#include <cstdio>

#include "ukemi/check_scene.h"
#include "ukemi/parallel.h"

namespace ukemi {

ExitCode CheckCommand(const CommandOptions& options) {
  std::string error;
  const std::optional<LoadOptions> load = MakeLoadOptions(options, error);
  if (!load) {
    PrintUsageError(error);
    return ExitCode::kInvalidInput;
  }
  std::vector<SceneCheck> checks(options.scenes.size());
  ExitCode code = ExitCode::kOk;
  RunInOrder(
      options.scenes.size(), options.jobs,
      [&](size_t i) { checks[i] = CheckScene(options.scenes[i], *load, {}, options.strict); },
      [&](size_t i) {
        const RunResult& r = checks[i].result;
        code = WorseExitCode(code, r.code);
        PrintToStderr(r.messages);
        const size_t runs = checks[i].sweep_runs;
        const std::string sweep = runs ? ", " + std::to_string(runs) + " runs" : "";
        if (r.code == ExitCode::kOk && !options.quiet) {
          std::printf("ok: %s (%s, strategy %s%s)\n", r.report.file.c_str(),
                      r.report.scenario.c_str(), r.report.strategy.c_str(), sweep.c_str());
          if (!r.report.robot.armature.empty())
            std::printf("  %s\n", r.report.robot.ArmatureLine().c_str());
        }
        std::fflush(stdout);
      });
  return code;
}

}  // namespace ukemi
