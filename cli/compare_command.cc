#include "cli/compare_command.h"

#include <cstdio>

#include "cli/interrupt.h"
#include "cli/status_line.h"
#include "ukemi/compare.h"
#include "ukemi/prechecks.h"

namespace ukemi {

ExitCode CompareCommand(const CommandOptions& options) {
  if (options.scenes.size() != 1) {
    PrintUsageError("compare takes exactly one scene");
    return ExitCode::kInvalidInput;
  }
  std::string error;
  const std::vector<std::string> strategies = ParseStrategyList(options.strategies, error);
  if (strategies.empty()) {
    PrintUsageError(error);
    return ExitCode::kInvalidInput;
  }
  InstallInterruptHandler();
  const std::optional<LoadOptions> load = MakeLoadOptions(options, error);
  if (!load) {
    PrintUsageError(error);
    return ExitCode::kInvalidInput;
  }
  StatusLine status(!options.quiet && StatusLine::StderrIsTerminal());
  CompareOptions compare;
  compare.load = *load;
  compare.strategies = strategies;
  compare.out_dir = options.out;
  compare.jobs = options.jobs;
  compare.plots = options.plots;
  compare.observer = &status;
  compare.on_run = [&status](size_t, const RunResult& run) {
    status.PrintAbove([&] { PrintToStderr(run.messages); });
  };
  const Comparison comparison = Compare(options.scenes.front(), compare);
  status.Close();
  ExitCode code = comparison.code;
  if (comparison.runs.empty()) {  // The folder cannot be written: nothing was simulated.
    PrintToStderr(comparison.messages);
    return code;
  }

  std::fputs(FormatComparison(comparison).c_str(), stdout);
  const OutputStatus json = WriteComparisonJson(comparison);
  if (json.ok) {
    std::printf("  outputs: %s\n", comparison.out_dir.c_str());
  } else {
    PrintToStderr(json.messages);
    code = WorseExitCode(code, ExitCode::kRuntimeFailure);
  }
  if (options.plots) {
    const PlotStatus plots = WriteComparisonPlots(comparison);
    std::string list;
    for (const std::string& f : plots.files) list += (list.empty() ? "" : ", ") + f;
    if (!plots.files.empty())
      std::printf("  plots: %s/{%s}\n", comparison.out_dir.c_str(), list.c_str());
    if (!plots.ok) {
      PrintToStderr(plots.messages);
      code = WorseExitCode(code, ExitCode::kRuntimeFailure);
    }
  }
  if (options.report) {
    const OutputStatus report = WriteComparisonReport(comparison);
    if (report.ok) {
      std::printf("  report: %s/report.html\n", comparison.out_dir.c_str());
    } else {
      PrintToStderr(report.messages);
      code = WorseExitCode(code, ExitCode::kRuntimeFailure);
    }
  }
  std::fflush(stdout);
  if (!options.video.empty()) PrintToStderr(RenderComparison(comparison, options.video).messages);
  return code;
}

}  // namespace ukemi
