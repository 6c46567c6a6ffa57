#include "controller/strategies.h"

#include <algorithm>

namespace ukemi {

const std::vector<std::string>& KnownStrategies() {
  // Gain strategies of thesis §3.4 and the preview controller of chapter 4 join this list as
  // they are built (controller issues).
  static const std::vector<std::string> kNames = {"none", "stiff"};
  return kNames;
}

bool StrategyDetectsFalls(const std::string& strategy) { return strategy == "stiff"; }

std::string DescribeStrategy(const std::string& strategy) {
  if (strategy == "none") return "none: no controller; servos hold the initial posture with the scenario's gains";
  if (strategy == "stiff")
    return "stiff: the thesis's fall controller (detection, fall direction, landing search, posture reshaping "
           "on a whole-body QP) with the default stiff gains kept through the impact (Fig. 3.14's reference)";
  return strategy + ": unknown";
}

}  // namespace ukemi
