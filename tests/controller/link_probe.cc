// Links every controller library and nothing else (tests/controller/link_test.sh reads its link
// line): the fall controller must build without Simbody.
#include "controller/fall/fall_controller.h"
#include "controller/strategies.h"

int main() {
  // Uses the fall library, so that the probe is a real client of it.
  return ukemi::fall::ParseGainStrategy(ukemi::KnownStrategies().front()) ? 0 : 1;
}
