#include "controller/strategies.h"

#include <algorithm>

namespace ukemi {

const std::vector<std::string>& KnownStrategies() {
  // The gain strategies of thesis §3.4 and the preview controller of chapter 4.
  static const std::vector<std::string> kNames = {"none", "stiff",    "oneshot",
                                                  "zero", "adaptive", "adaptive_mpc"};
  return kNames;
}

bool StrategyDetectsFalls(const std::string& strategy) {
  return strategy == "stiff" || strategy == "oneshot" || strategy == "zero" ||
         strategy == "adaptive" || strategy == "adaptive_mpc";
}

std::string DescribeStrategy(const std::string& strategy) {
  if (strategy == "none")
    return "none: no controller; servos hold the initial posture with the scenario's gains";
  if (strategy == "stiff")
    return "stiff: the thesis's fall controller (detection, fall direction, landing search, "
           "posture reshaping "
           "on a whole-body QP) with the default stiff gains kept through the impact (Fig. 3.14's "
           "reference)";
  if (strategy == "oneshot")
    return "oneshot: stiff's controller, and the landing limbs' gains cut to P/1000, D/100 2-3 "
           "control "
           "ticks before their predicted impact (thesis §2.4)";
  if (strategy == "zero")
    return "zero: stiff's controller, and the landing limbs' servos off (K = B = 0) 2-3 control "
           "ticks "
           "before their predicted impact";
  if (strategy == "adaptive")
    return "adaptive: zero gains just before each landing limb's impact, then the adaptive-gain QP "
           "(Eq. 3.22-3.26) chooses its joints' K and B; gains ramp back at rest (§3.3, §3.5)";
  if (strategy == "adaptive_mpc")
    return "adaptive_mpc: adaptive, and after the impact a preview (torque-limited force "
           "polytopes per limb, a force-distribution QP, one LMPC per contact; thesis chapter 4) "
           "gives the CoM trajectory the adaptive-gain QP tracks until the CoM is slower than "
           "1 cm/s";
  return strategy + ": unknown";
}

}  // namespace ukemi
