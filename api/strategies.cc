#include "ukemi/strategies.h"

#include "controller/strategies.h"

namespace ukemi {

std::vector<std::string> StrategyNames() { return KnownStrategies(); }

std::string StrategyDescription(const std::string& strategy) { return DescribeStrategy(strategy); }

}  // namespace ukemi
