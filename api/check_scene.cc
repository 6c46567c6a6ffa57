#include "ukemi/check_scene.h"

#include "sweep/run_record.h"
#include "sweep/sweep_outputs.h"
#include "sweep/sweep_plan.h"
#include "ukemi/simulate.h"
#include "ukemi/sweep.h"

namespace ukemi {

SceneCheck CheckScene(const std::string& path, const LoadOptions& load, const RunOptions& run,
                      bool strict) {
  SceneCheck check;
  const LoadedScene scene = LoadScene(path, load);
  check.result = Check(scene, run);
  if (strict && check.result.code == ExitCode::kOk) {
    size_t warnings = 0;
    for (const Diagnostic& d : check.result.diagnostics)
      warnings += d.severity == Severity::kWarning ? 1 : 0;
    if (warnings > 0) {
      check.result.code = ExitCode::kInvalidInput;
      check.result.messages += path + ": error: " + std::to_string(warnings) + " warning" +
                               (warnings == 1 ? "" : "s") +
                               ", and --strict makes warnings errors\n";
      return check;
    }
  }
  check.sweep_runs = SweepRuns(scene);
  if (check.result.code != ExitCode::kOk || check.sweep_runs == 0) return check;
  // The sweep's first and last runs.
  const SweepPlan plan(scene.scenario->variations);
  for (size_t index : {size_t{0}, plan.runs() - 1}) {
    LoadOptions o = load;
    for (const auto& [key, value] : plan.Overrides(index)) o.sets.push_back(key + "=" + value);
    RunResult checked = Check(LoadScene(path, o), run);
    if (checked.code == ExitCode::kOk) continue;
    RunRecord record;
    for (const Variation& v : plan.variations()) record.keys.push_back(v.key);
    record.values = plan.Values(index);
    checked.messages = path + ": error: run " + std::to_string(index) + " of the sweep (" +
                       DescribeRunValues(record) + ") is invalid:\n" + checked.messages;
    check.result = std::move(checked);
    return check;
  }
  return check;
}

}  // namespace ukemi
