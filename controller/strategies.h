#pragma once
// The fall-controller strategies this build provides, by name, and what each can report.
// The scenario language accepts only these names (an unknown one lists them).
#include <memory>
#include <string>
#include <vector>

namespace ukemi {

class ControlHook;
struct ControllerSpec;
class RobotModel;

/// Names accepted by `controller STRATEGY` and `--strategy`, in a stable order.
const std::vector<std::string>& KnownStrategies();

/// Whether runs under this strategy detect falls (needed by `expect fall detected within`,
/// `expect no fall detected`, `expect no fall singularity at impact`).
bool StrategyDetectsFalls(const std::string& strategy);

/// One line per strategy for `--help` and docs.
std::string DescribeStrategy(const std::string& strategy);

}  // namespace ukemi
