#include "api/run_and_write.h"

#include "ukemi/exit_code.h"
#include "ukemi/simulate.h"

namespace ukemi {

RunResult SimulateAndWrite(const LoadedScene& scene, RunObserver* observer, size_t index,
                           const OutputOptions& outputs, std::string& written_dir,
                           const RunFolderExtras& extras) {
  written_dir.clear();
  if (!scene.ok()) return Simulate(scene);
  RunOptions options;
  if (observer) {
    observer->RunStarted(index, scene.scenario->name, scene.scenario->world.sim.duration_s);
    options.progress = [observer, index](double t) { return observer->RunAdvanced(index, t); };
  }
  RunResult result = Simulate(scene, options);
  if (observer) observer->RunEnded(index);
  if (!result.simulated) return result;
  const OutputStatus written = WriteRunFolder(result, outputs, extras);
  RecordOutputStatus(result, written);
  written_dir = written.out_dir;
  return result;
}

}  // namespace ukemi
