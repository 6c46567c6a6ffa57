#include "cli/merge_command.h"

#include <cstdio>

#include "ukemi/sweep_merge.h"

namespace ukemi {

ExitCode MergeAndPrint(const std::vector<std::string>& dirs, const std::string& out,
                       const std::string& metric, bool quiet, bool report) {
  const MergeResult merged = MergeSweep(dirs, out, metric, report);
  if (!merged.error.empty()) {
    PrintUsageError(merged.error);
    return merged.code;
  }
  std::fputs(merged.summary.c_str(), stdout);
  if (!quiet && !merged.summary.empty()) {
    std::string list;
    for (const std::string& f : merged.files) list += (list.empty() ? "" : ", ") + f;
    std::printf("  outputs: %s/{%s}\n", out.c_str(), list.c_str());
  }
  std::fflush(stdout);
  if (!merged.messages.empty()) PrintToStderr("ukemi: " + merged.messages);
  return merged.code;
}

ExitCode MergeCommand(const CommandOptions& options) {
  const std::string out = options.out.empty() ? options.scenes.front() : options.out;
  return MergeAndPrint(options.scenes, out, options.metric, options.quiet, options.report);
}

}  // namespace ukemi
