// The fall controller's cost on a real fall (issue "Pre-impact fall control", docs/benchmarks.md):
// runs a scene REPEATS times under each QP backend and under `none`, and prints the medians over
// the runs of: the controller tick (falling phase: detection + direction + landing search + QP +
// integration) median and max, the QP solve median and max, and the scene's wall time with and
// without the controller. Pin it to one core for stable figures:
//   taskset -c 1 build/bin/controller_tick_bench [SCENE] [REPEATS]
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "bench/common/median.h"
#include "ukemi/ukemi.h"

namespace {

using ukemi::bench::Median;

struct Figures {
  std::vector<double> tick_median, tick_max, qp_median, qp_max, wall, controller, steps;
};

/// Holds the posture like `none`, but as a hook: World then ends its steps at every control tick,
/// which is the engine's share of a controller's cost.
class NoopHook final : public ukemi::ControlHook {
 public:
  void Tick(const ukemi::SensorReadings&, const ukemi::RobotModel&, ukemi::ServoCommand&) override {}
};

Figures Run(const std::string& scene, const std::string& strategy, const std::string& backend, int repeats,
            ukemi::ControlHook* hook = nullptr) {
  ukemi::LoadOptions load;
  load.strategy = strategy;
  if (!backend.empty()) load.sets.push_back("controller.qp=" + backend);
  const ukemi::LoadedScene loaded = ukemi::LoadScene(scene, load);
  Figures f;
  for (int r = 0; r < repeats; ++r) {
    ukemi::RunOptions options;
    options.hook = hook;
    const ukemi::RunResult result = ukemi::Simulate(loaded, options);
    if (!result.simulated) {
      fmt::print(stderr, "{}\n", result.messages);
      std::exit(2);
    }
    const ukemi::Metrics& m = result.report.metrics;
    f.wall.push_back(result.report.wall_time_s);
    f.controller.push_back(m.controller_time_s.value_or(0));
    if (m.control_tick_ms_median) f.tick_median.push_back(*m.control_tick_ms_median);
    if (m.control_tick_ms_max) f.tick_max.push_back(*m.control_tick_ms_max);
    if (m.qp_solve_ms_median) f.qp_median.push_back(*m.qp_solve_ms_median);
    if (m.qp_solve_ms_max) f.qp_max.push_back(*m.qp_solve_ms_max);
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string scene = argc > 1 ? argv[1] : std::string(UKEMI_SOURCE_DIR) + "/scenes/front_fall.fall";
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const Figures none = Run(scene, "none", "", repeats);
  fmt::print("{} ({} runs each; medians over runs)\n", scene, repeats);
  fmt::print("{:<28} {:>12} {:>12} {:>12} {:>12} {:>10} {:>9} {:>13}\n", "strategy / backend", "tick med ms",
             "tick max ms", "qp med ms", "qp max ms", "wall s", "vs none", "controller s");
  fmt::print("{:<28} {:>12} {:>12} {:>12} {:>12} {:>10.3f} {:>9}\n", "none", "-", "-", "-", "-", Median(none.wall),
             "1.00");
  NoopHook noop;
  const Figures hooked = Run(scene, "none", "", repeats, &noop);
  fmt::print("{:<28} {:>12} {:>12} {:>12} {:>12} {:>10.3f} {:>9.2f}\n", "none + no-op hook", "-", "-", "-", "-",
             Median(hooked.wall), Median(hooked.wall) / Median(none.wall));
  for (const char* backend : {"goldfarb_idnani", "alglib"}) {
    const Figures f = Run(scene, "stiff", backend, repeats);
    fmt::print("{:<28} {:>12.4f} {:>12.4f} {:>12.4f} {:>12.4f} {:>10.3f} {:>9.2f} {:>13.4f}\n",
               "stiff / " + std::string(backend), Median(f.tick_median), Median(f.tick_max), Median(f.qp_median),
               Median(f.qp_max), Median(f.wall), Median(f.wall) / Median(none.wall), Median(f.controller));
  }
  return 0;
}
