#pragma once
// The built-in fall-controller strategies (docs/controllers.md): the names a scenario's
// `controller STRATEGY` line, LoadOptions::strategy and `--strategy` accept.
#include <string>
#include <vector>

namespace ukemi {

/// The built-in strategy names, in a stable order ("none", "stiff", ..., "adaptive_mpc").
/// `controller external NAME` (a ControllerRegistry's) is not among them.
std::vector<std::string> StrategyNames();

/// One line describing `strategy` for help texts: its name and what it does.
std::string StrategyDescription(const std::string& strategy);

}  // namespace ukemi
