// The fall controller's cost on a real fall (issue "Pre-impact fall control", docs/benchmarks.md):
// runs a scene REPEATS times under each QP backend and under `none`, and prints the medians over
// the runs of: the controller tick (falling phase: detection + direction + landing search + QP +
// integration) median and max, the QP solve median and max, and the scene's wall time with and
// without the controller. Pin it to one core for stable figures:
//   taskset -c 1 build/bin/controller_tick_bench [SCENE] [REPEATS]
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "api/control_hook_factory.h"
#include "bench/common/median.h"
#include "bench/controller/tick_allocations.h"
#include "controller/qp/qp.h"
#include "controller/qp/qp_io.h"
#include "controller/tasks/tasks.h"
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

/// Heap allocations per control tick of `strategy` on `scene`, by phase, after the first `warmup`
/// ticks of each phase: median and max in all and inside the RobotModel queries, and the frame
/// look-ups by name per tick.
void PrintTickAllocations(const std::string& scene, const std::string& strategy, size_t warmup) {
  ukemi::LoadOptions load;
  load.strategy = strategy;
  const ukemi::LoadedScene direct = ukemi::LoadScene(scene, load);
  std::map<std::string, ukemi::bench::TickAllocations> by_phase;
  ukemi::ControllerRegistry registry;
  registry.Register("counted", [&](const ukemi::RobotModel& model, const ukemi::ControllerSpec&) {
    return ukemi::bench::CountAllocations(
        ukemi::MakeControlHook(*direct.scenario, model, ukemi::StandardRobotDirs()), &by_phase);
  });
  load = {};
  load.sets.push_back("controller.external=counted");
  ukemi::RunOptions options;
  options.controllers = &registry;
  const ukemi::RunResult r = ukemi::Simulate(ukemi::LoadScene(scene, load), options);
  if (!r.simulated) {
    fmt::print(stderr, "{}\n", r.messages);
    std::exit(2);
  }
  fmt::print("\nheap allocations per control tick, {} (after {} ticks of each phase)\n", strategy,
             warmup);
  fmt::print("{:<10} {:>6} {:>12} {:>10} {:>12} {:>10} {:>14}\n", "phase", "ticks", "total med",
             "total max", "model med", "model max", "FindFrame/tick");
  for (const auto& [phase, a] : by_phase) {
    if (a.total.size() <= warmup) continue;
    std::vector<double> total(a.total.begin() + static_cast<long>(warmup), a.total.end());
    std::vector<double> model(a.model.begin() + static_cast<long>(warmup), a.model.end());
    std::vector<double> find(a.find_frame.begin() + static_cast<long>(warmup), a.find_frame.end());
    fmt::print("{:<10} {:>6} {:>12} {:>10} {:>12} {:>10} {:>14}\n", phase, total.size(),
               Median(total), *std::max_element(total.begin(), total.end()), Median(model),
               *std::max_element(model.begin(), model.end()), Median(find));
  }
  // Which queries allocate: every tick of the falling phase, warm-up included.
  if (const auto it = by_phase.find("falling"); it != by_phase.end()) {
    const double ticks = static_cast<double>(it->second.total.size());
    fmt::print("\nRobotModel queries in the falling phase ({} ticks)\n{:<26} {:>12} {:>18}\n",
               ticks, "query", "calls/tick", "allocations/call");
    const std::map<std::string, ukemi::bench::QueryAllocations> sorted(it->second.queries.begin(),
                                                                       it->second.queries.end());
    for (const auto& [query, q] : sorted)
      fmt::print("{:<26} {:>12.1f} {:>18.2f}\n", query, static_cast<double>(q.calls) / ticks,
                 static_cast<double>(q.allocations) / static_cast<double>(q.calls));
  }
}

/// Evaluates one task of each kind on the World's model at a moving state, a few times each,
/// and records what the evaluations after the first allocate (each into its kept TaskTerms).
class TaskAllocationHook final : public ukemi::ControlHook {
 public:
  explicit TaskAllocationHook(double at_s) : at_s_(at_s) {}
  void Tick(const ukemi::SensorReadings& in, const ukemi::RobotModel& model,
            ukemi::ServoCommand&) override {
    if (done_ || in.t < at_s_) return;
    done_ = true;
    namespace tk = ukemi::tasks;
    tk::PostureTask posture(model, model.joint_q());
    tk::PostureTask posture_ref(model, model.joint_q());
    posture_ref.set_reference_state(model.joint_q(), model.joint_qd());
    tk::ComTask com(model.Com());
    tk::ComTask com_trajectory(model.Com());
    com_trajectory.set_trajectory(model.Com(), Eigen::Vector3d(0.1, 0, 0),
                                  Eigen::Vector3d(0, 0, 1));
    Eigen::MatrixXd axes(2, 3);
    axes << 1, 0, 0, 0, 1, 0;
    tk::PositionTask position("R_wrist", Eigen::Vector3d(0.02, 0, 0), axes,
                              Eigen::Vector3d::Zero());
    tk::VectorOrientationTask orientation("torso", Eigen::Vector3d::UnitZ(),
                                          Eigen::Vector3d::UnitZ());
    tk::DirectionTask direction("R_shoulder", Eigen::Vector3d::Zero(), "R_wrist",
                                Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ());
    tk::RelativeDistanceTask::Side right, left;
    right.frame = "R_wrist";
    left.frame = "L_wrist";
    tk::RelativeDistanceTask relative(right, left);
    const std::vector<std::pair<const char*, const tk::Task*>> all = {
        {"posture", &posture},
        {"posture on references", &posture_ref},
        {"com", &com},
        {"com trajectory", &com_trajectory},
        {"position", &position},
        {"vector orientation", &orientation},
        {"direction", &direction},
        {"relative distance", &relative}};
    const Eigen::VectorXd& v = model.generalized_velocity();
    for (const auto& [name, task] : all) {
      tk::TaskTerms terms;
      Eigen::VectorXd a;
      task->Evaluate(model, terms);  // Sizes the kept storage and resolves the frames.
      task->DesiredAcceleration(terms, v, a);
      const std::uint64_t before = ukemi::bench::AllocationCount();
      for (int k = 0; k < 10; ++k) {
        task->Evaluate(model, terms);
        task->DesiredAcceleration(terms, v, a);
      }
      counts.emplace_back(name, static_cast<double>(ukemi::bench::AllocationCount() - before) / 10);
    }
  }
  std::vector<std::pair<std::string, double>> counts;

 private:
  double at_s_;
  bool done_ = false;
};

/// Allocations per task evaluation (Evaluate into kept terms, then DesiredAcceleration), on
/// `scene`'s robot at `at_s` under `none` (the robot moving).
void PrintTaskAllocations(const std::string& scene, double at_s) {
  TaskAllocationHook hook(at_s);
  ukemi::RunOptions options;
  options.hook = &hook;
  ukemi::LoadOptions load;
  load.strategy = "none";
  const ukemi::RunResult r = ukemi::Simulate(ukemi::LoadScene(scene, load), options);
  if (!r.simulated) {
    fmt::print(stderr, "{}\n", r.messages);
    std::exit(2);
  }
  fmt::print("\nheap allocations per task evaluation after the first (t = {} s)\n", at_s);
  for (const auto& [name, n] : hook.counts) fmt::print("  {:<24} {:>6}\n", name, n);
}

/// The QP backends' own allocations per Solve on the dumped problems of tests/controller/qp/data,
/// after one warm-up solve of each.
void PrintQpAllocations() {
  const std::string dir = std::string(UKEMI_SOURCE_DIR) + "/tests/controller/qp/data/";
  fmt::print("\nheap allocations per QP solve (second solve of the same problem)\n");
  for (const char* file :
       {"front_fall_wbc_t0.945.qp", "front_fall_adaptive_t1.295.qp", "wall_push_fdqp_t0.930.qp"}) {
    std::string error;
    const std::optional<ukemi::qp::QpProblem> p = ukemi::qp::ReadQpProblem(dir + file, &error);
    if (!p) {
      fmt::print(stderr, "{}\n", error);
      continue;
    }
    for (const std::string& backend : ukemi::qp::QpBackends()) {
      auto solver = ukemi::qp::MakeQpSolver(backend);
      solver->Solve(*p);
      const std::uint64_t before = ukemi::bench::AllocationCount();
      const ukemi::qp::QpResult result = solver->Solve(*p);
      fmt::print("  {:<32} {:<16} {:>6} allocations\n", file, backend,
                 ukemi::bench::AllocationCount() - before);
      (void)result;
    }
  }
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
  PrintTickAllocations(scene, "stiff", 20);
  PrintTaskAllocations(scene, 0.9);
  PrintQpAllocations();
  return 0;
}
