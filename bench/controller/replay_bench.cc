// How much of a strategy's real-time factor is the controller's compute, and how much is the
// fall it produces (issue "Post-impact compliance", docs/benchmarks.md): runs SCENE under
// STRATEGY while recording every servo command the controller sends, then replays those
// commands, tick for tick, from a hook that computes nothing. The replay integrates the same
// fall (the commands, and so the trajectory, are identical: checked below), so its wall time
// is the engine's share alone, and
//   rtf(replay) / rtf(none)   is the ratio the strategy would keep with a controller of zero cost;
//   rtf(strategy) / rtf(none) is the ratio it keeps.
// Pin it to one core for stable figures:
//   taskset -c 1 build/bin/replay_bench [SCENE] [STRATEGY] [REPEATS]
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "api/control_hook_factory.h"
#include "bench/common/median.h"
#include "ukemi/ukemi.h"

namespace {

struct TapeEntry {
  double t = 0;
  ukemi::ServoCommand cmd;
  std::string phase;
};

/// The scenario's own controller, each command it sends appended to `tape`.
class RecordingHook final : public ukemi::ControlHook {
 public:
  RecordingHook(std::unique_ptr<ukemi::ControlHook> inner, std::vector<TapeEntry>* tape)
      : inner_(std::move(inner)), tape_(tape) {}
  void Tick(const ukemi::SensorReadings& s, const ukemi::RobotModel& model,
            ukemi::ServoCommand& cmd) override {
    inner_->Tick(s, model, cmd);
    tape_->push_back({s.t, cmd, inner_->phase()});
  }
  std::string phase() const override { return inner_->phase(); }
  void Finish(ukemi::ControllerLog& log) override { inner_->Finish(log); }

 private:
  std::unique_ptr<ukemi::ControlHook> inner_;
  std::vector<TapeEntry>* tape_;
};

/// Sends the recorded commands back, computing nothing; counts ticks whose time differs.
class ReplayHook final : public ukemi::ControlHook {
 public:
  explicit ReplayHook(const std::vector<TapeEntry>& tape) : tape_(tape) {}
  void Tick(const ukemi::SensorReadings& s, const ukemi::RobotModel&,
            ukemi::ServoCommand& cmd) override {
    if (next_ >= tape_.size() || std::abs(tape_[next_].t - s.t) > 1e-12) {
      ++mismatches_;
      return;
    }
    cmd = tape_[next_].cmd;
    phase_ = tape_[next_].phase;
    ++next_;
  }
  std::string phase() const override { return phase_; }
  void Reset() {
    next_ = 0;
    phase_ = "standing";
  }
  int mismatches() const { return mismatches_; }

 private:
  const std::vector<TapeEntry>& tape_;
  std::size_t next_ = 0;
  std::string phase_ = "standing";
  int mismatches_ = 0;
};

using ukemi::bench::Median;

ukemi::LoadedScene Load(const std::string& scene, const std::string& strategy,
                        const std::vector<std::string>& sets = {}) {
  ukemi::LoadOptions load;
  if (!strategy.empty()) load.strategy = strategy;
  load.sets = sets;
  ukemi::LoadedScene loaded = ukemi::LoadScene(scene, load);
  if (!loaded.ok()) {
    fmt::print(stderr, "{}\n", loaded.FormatDiagnostics());
    std::exit(2);
  }
  return loaded;
}

ukemi::RunResult Run(const ukemi::LoadedScene& loaded, ukemi::RunOptions options) {
  ukemi::RunResult r = ukemi::Simulate(loaded, options);
  if (!r.simulated || !r.report.complete) {
    fmt::print(stderr, "{}\n", r.messages);
    std::exit(2);
  }
  return r;
}

/// The figures that must agree between the recorded run and its replay (9 significant digits).
std::string Fingerprint(const ukemi::RunResult& r) {
  const ukemi::Metrics& m = r.report.metrics;
  return fmt::format("imu {:.9g} first impact {:.9g} final com speed {:.9g} stops {} steps {}",
                     m.imu_peak_mps2.value_or(-1), m.first_impact_s.value_or(-1),
                     m.final_com_speed_mps.value_or(-1), m.joint_limit_hits,
                     r.recording.integrator_steps);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string scene =
      argc > 1 ? argv[1] : std::string(UKEMI_SOURCE_DIR) + "/scenes/front_fall.fall";
  const std::string strategy = argc > 2 ? argv[2] : "adaptive";
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;

  const ukemi::LoadedScene none = Load(scene, "none");
  const ukemi::LoadedScene direct = Load(scene, strategy);
  // The recorded run: the scenario's controller built by the tool's own factory, wrapped.
  std::vector<TapeEntry> tape;
  ukemi::ControllerRegistry registry;
  registry.Register("recorded", [&](const ukemi::RobotModel& model, const ukemi::ControllerSpec&) {
    return std::make_unique<RecordingHook>(
        ukemi::MakeControlHook(*direct.scenario, model, ukemi::StandardRobotDirs()), &tape);
  });
  const ukemi::LoadedScene recorded = Load(scene, "", {"controller.external=recorded"});
  ukemi::RunOptions record_options;
  record_options.controllers = &registry;
  const ukemi::RunResult reference = Run(recorded, record_options);

  std::vector<double> wall_none, wall_direct, wall_replay, controller_s;
  long long steps_none = 0, steps_direct = 0, steps_replay = 0;
  ReplayHook replay(tape);
  std::string replayed;
  for (int i = 0; i < repeats; ++i) {
    const ukemi::RunResult n = Run(none, {});
    wall_none.push_back(n.report.wall_time_s);
    steps_none = n.recording.integrator_steps;
    const ukemi::RunResult d = Run(direct, {});
    steps_direct = d.recording.integrator_steps;
    wall_direct.push_back(d.report.wall_time_s);
    controller_s.push_back(d.report.metrics.controller_time_s.value_or(0));
    replay.Reset();
    ukemi::RunOptions options;
    options.hook = &replay;
    const ukemi::RunResult r = Run(direct, options);
    wall_replay.push_back(r.report.wall_time_s);
    steps_replay = r.recording.integrator_steps;
    replayed = Fingerprint(r);
  }
  const double sim = reference.report.sim_time_s;
  const double rtf_none = sim / Median(wall_none), rtf_direct = sim / Median(wall_direct),
               rtf_replay = sim / Median(wall_replay);
  fmt::print("{} under {} ({} ticks recorded; medians of {} runs)\n", scene, strategy, tape.size(),
             repeats);
  const std::string recorded_fingerprint = Fingerprint(reference);
  const bool same = replayed == recorded_fingerprint && replay.mismatches() == 0;
  fmt::print("recorded run: {}\n", recorded_fingerprint);
  fmt::print("replayed run: {}  ({})\n", replayed, same ? "identical" : "DIFFERENT");
  fmt::print("{:<34} {:>9} {:>9} {:>10} {:>16}\n", "run", "wall s", "rtf", "vs none",
             "integrator steps");
  fmt::print("{:<34} {:>9.4f} {:>9.2f} {:>10.2f} {:>16}\n", "none", Median(wall_none), rtf_none,
             1.0, steps_none);
  fmt::print("{:<34} {:>9.4f} {:>9.2f} {:>10.2f} {:>16}\n", strategy, Median(wall_direct),
             rtf_direct, rtf_direct / rtf_none, steps_direct);
  fmt::print("{:<34} {:>9.4f} {:>9.2f} {:>10.2f} {:>16}\n", strategy + " replayed (no controller)",
             Median(wall_replay), rtf_replay, rtf_replay / rtf_none, steps_replay);
  fmt::print("controller's own time: {:.4f} s, {:.0f} % of the {} run's wall time\n",
             Median(controller_s), 100 * Median(controller_s) / Median(wall_direct), strategy);
  return same ? 0 : 1;
}
