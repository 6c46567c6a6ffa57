#pragma once
// How ukemi::Check and ukemi::Simulate run a loaded scene: which controllers scenario files
// may name, an optional controller that replaces the scenario's, and a progress callback.
#include <functional>
#include <string>

#include "engine/world/control_hook.h"
#include "ukemi/controller_registry.h"

namespace ukemi {

struct RunOptions {
  /// Resolves `controller external NAME`; may be null (such a scene is then invalid input).
  /// Not owned; must outlive the call.
  const ControllerRegistry* controllers = nullptr;
  /// When set, runs this controller instead of the scenario's (the scenario's period still
  /// applies). Not owned; one run at a time (a hook keeps state). The report's strategy is
  /// "external:" + hook_name.
  ControlHook* hook = nullptr;
  std::string hook_name = "custom";
  /// Called about every 50 ms of simulated time with t [s], on the simulating thread. Returning
  /// false stops the run: it ends incomplete with ExitCode::kInterrupted.
  std::function<bool(double t_s)> progress;
};

}  // namespace ukemi
