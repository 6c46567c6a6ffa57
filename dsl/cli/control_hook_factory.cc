#include "dsl/cli/control_hook_factory.h"

#include "engine/common/error.h"

namespace ukemi {

std::unique_ptr<ControlHook> MakeControlHook(const ControllerSpec& spec,
                                             const RobotModel& /*model*/) {
  if (spec.strategy == "none" || spec.strategy == "stiff") return nullptr;
  throw InputError(spec.where, "strategy '" + spec.strategy + "' cannot be run by this build",
                   "use 'none' or 'stiff'");
}

}  // namespace ukemi
