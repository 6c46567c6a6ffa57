// Real-time factor (simulated seconds per wall second) of the reference drop: hrp4like in
// half-sitting dropped from 1 m onto flat ground, default stiff servos, no controller, 3 s.
// Variants change one SimulationSettings field each, to show where the time goes; the same drop
// in MuJoCo 2.2.2 gives a scale. Every run also checks the drop oracle (first impact at
// √(2·1 m/g) = 0.4515 s), so a faster setting that broke the physics shows.
//   build/bin/engine_bench                       # all, median of 5 (about 2 minutes)
//   build/bin/engine_bench --benchmark_filter=mujoco
//   build/bin/engine_bench --repetitions=1       # e.g. under valgrind --tool=callgrind
// A summary with the medians and the ukemi/MuJoCo ratio goes to stderr at the end.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/common/median.h"
#include "bench/engine/drop_scenario.h"
#include "bench/engine/mujoco_drop.h"
#include "engine/world/world.h"

namespace ukemi::bench {
namespace {

constexpr int kDefaultRepetitions = 5;

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of this (the only) thread: on a loaded machine the wall-clock rtf measures the
// scheduler as much as the simulator; rtf_cpu measures the simulator.
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Wall and CPU seconds of the timed runs of one repetition.
struct Timed {
  double wall_s = 0, cpu_s = 0;
  Clock::time_point wall0;
  double cpu0 = 0;
  void Start() {
    wall0 = Clock::now();
    cpu0 = ThreadCpuSeconds();
  }
  void Stop() {
    wall_s += SecondsSince(wall0);
    cpu_s += ThreadCpuSeconds() - cpu0;
  }
};

/// One repetition's figures, kept for the summary (Google Benchmark's reporters do not hand
/// the aggregates back to main).
struct Repetition {
  double rtf = 0, rtf_cpu = 0, steps_per_sim_s = 0;
  double first_impact_s = -1, fall_qd_max = 0, end_base_z = 0, slide_m = 0;
};
std::map<std::string, std::vector<Repetition>>& Repetitions() {
  static std::map<std::string, std::vector<Repetition>> samples;
  return samples;
}

using ukemi::bench::Median;

std::string ImpactLabel(double first_impact_s) {
  if (first_impact_s < 0) return "no impact!";
  const bool ok = std::abs(first_impact_s - kExpectedImpact) <= kImpactTolerance;
  return ok ? "impact ok" : "IMPACT OFF";
}

/// Figures of the timed runs of one repetition, turned into counters.
/// fall_qd_max: largest joint speed before the impact [rad/s], ≈ 0 when the servos hold still;
/// end_base_z: waist height at the end [m] (0.77 standing, ≈ 0.1 lying); slide_m: horizontal
/// travel of the waist from the impact to the end [m].
void SetCounters(benchmark::State& state, const std::string& key, double sim_s, const Timed& timed,
                 double steps, const Repetition& physics) {
  Repetition s = physics;
  s.rtf = sim_s / timed.wall_s;
  s.rtf_cpu = sim_s / timed.cpu_s;
  s.steps_per_sim_s = steps / sim_s;
  Repetitions()[key].push_back(s);
  state.counters["rtf"] = s.rtf;
  state.counters["rtf_cpu"] = s.rtf_cpu;
  state.counters["steps_per_s"] = s.steps_per_sim_s;
  state.counters["first_impact_s"] = s.first_impact_s;
  state.counters["fall_qd_max"] = s.fall_qd_max;
  state.counters["end_base_z"] = s.end_base_z;
  state.counters["slide_m"] = s.slide_m;
  state.SetLabel(ImpactLabel(s.first_impact_s));
}

struct UkemiVariant {
  std::string name;
  SimulationSettings sim;
  const BenchRobot* robot = &Hrp4like();
};

std::vector<UkemiVariant> UkemiVariants() {
  const SimulationSettings base;  // SemiExplicitEuler2, accuracy 1e-3, steps <= 5 ms, v_t 0.05, record 1 ms.
  auto with = [&](auto change) {
    SimulationSettings s = base;
    change(s);
    return s;
  };
  return {
      {"ukemi/default", base},
      {"ukemi/vt_0.01", with([](SimulationSettings& s) { s.friction_transition_velocity = 0.01; })},
      {"ukemi/vt_0.1", with([](SimulationSettings& s) { s.friction_transition_velocity = 0.1; })},
      {"ukemi/rk_merson",
       with([](SimulationSettings& s) { s.integrator = IntegratorKind::kRungeKuttaMerson; })},
      {"ukemi/record_5ms", with([](SimulationSettings& s) { s.record_period_s = 0.005; })},
      {"ukemi/accuracy_1e-3", with([](SimulationSettings& s) { s.accuracy = 1e-3; })},
      {"ukemi/jvrc1", base, &Jvrc1()},
  };
}

/// Times World::Run only; building (and destroying) the World and its Recording is paused out
/// and reported as build_ms.
void UkemiDrop(benchmark::State& state, const UkemiVariant& variant) {
  const WorldSpec spec = DropSpec(*variant.robot, variant.sim);
  Timed timed;
  Repetition physics;  // Of the last run (every run is the same deterministic simulation).
  double sim_s = 0, build_s = 0, steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const auto t_build = Clock::now();
    auto world = std::make_unique<World>(variant.robot->robot, spec);
    build_s += SecondsSince(t_build);
    std::optional<Recording> rec;
    state.ResumeTiming();

    timed.Start();
    rec = world->Run(nullptr);
    timed.Stop();

    state.PauseTiming();
    if (!rec->complete) {
      state.SkipWithError(rec->failure.c_str());
      break;
    }
    sim_s += rec->t.back();
    steps += static_cast<double>(rec->integrator_steps);
    physics = Repetition{};
    for (const FirstContact& c : rec->first_contacts)
      if (!c.at_start) {
        physics.first_impact_s = c.time_s;
        break;
      }
    size_t impact_sample = rec->num_samples() - 1;
    for (size_t k = 0; k < rec->num_samples(); ++k) {
      if (rec->t[k] >= physics.first_impact_s) {
        impact_sample = std::min(impact_sample, k);
        continue;
      }
      for (size_t j = 0; j < rec->nj(); ++j)
        physics.fall_qd_max = std::max(physics.fall_qd_max, std::abs(rec->Joint(rec->qd, k, j)));
    }
    physics.end_base_z = rec->base.back().p.z();
    physics.slide_m = (rec->base.back().p - rec->base[impact_sample].p).head<2>().norm();
    rec.reset();
    world.reset();
    state.ResumeTiming();
  }
  if (sim_s <= 0) return;
  SetCounters(state, variant.name, sim_s, timed, steps, physics);
  state.counters["build_ms"] = 1e3 * build_s / static_cast<double>(state.iterations());
}

/// Building the drop World alone (URDF already parsed): Simbody system, contact, initial state.
void UkemiBuildWorld(benchmark::State& state) {
  const WorldSpec spec = DropSpec(Hrp4like(), SimulationSettings{});
  for (auto _ : state) {
    World world(Hrp4like().robot, spec);
    benchmark::DoNotOptimize(&world);
  }
}

void MujocoDropBench(benchmark::State& state, const std::string& key, const BenchRobot& robot,
                     double timestep_s, ServoDamping damping) {
  std::unique_ptr<MujocoDrop> drop;
  const auto t_load = Clock::now();
  try {
    drop = std::make_unique<MujocoDrop>(robot.robot, robot.posture, kDropHeight, timestep_s,
                                        damping);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    for (auto _ : state) {
    }
    return;
  }
  const double load_s = SecondsSince(t_load);
  Timed timed;
  Repetition physics;
  double sim_s = 0, steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    drop->Reset();
    state.ResumeTiming();
    timed.Start();
    const MujocoRunResult r = drop->Run(kDuration);
    timed.Stop();
    if (!r.finite) {
      state.SkipWithError("MuJoCo's state became non-finite or was reset (bad qacc)");
      break;
    }
    sim_s += r.sim_s;
    steps += static_cast<double>(r.steps);
    physics.first_impact_s = r.first_impact_s;
    physics.fall_qd_max = r.fall_qd_max;
    physics.end_base_z = r.end_base_z;
    physics.slide_m = r.slide_m;
  }
  if (sim_s <= 0) return;
  SetCounters(state, key, sim_s, timed, steps, physics);
  state.counters["load_ms"] = 1e3 * load_s;  // mj_loadXML + initial pose + gains, once.
}

void RegisterAll(int repetitions) {
  for (const UkemiVariant& v : UkemiVariants()) {
    benchmark::RegisterBenchmark(v.name.c_str(), [v](benchmark::State& s) { UkemiDrop(s, v); })
        ->Iterations(1)  // One 3 s run is long enough to time; repetitions give the spread.
        ->Repetitions(repetitions)
        ->ReportAggregatesOnly(true)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("ukemi/build_world", UkemiBuildWorld)
      ->Repetitions(repetitions)
      ->ReportAggregatesOnly(true)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  struct MujocoVariant {
    std::string name;
    const BenchRobot* robot;
    double timestep_s;
    ServoDamping damping;
  };
  const MujocoVariant mujoco[] = {
      // MuJoCo's default timestep.
      {"mujoco/dt_0.002", &Hrp4like(), 0.002, ServoDamping::kExplicit},
      {"mujoco/dt_0.001", &Hrp4like(), 0.001, ServoDamping::kExplicit},
      {"mujoco/dt_0.002_implicit_damping", &Hrp4like(), 0.002, ServoDamping::kImplicit},
      {"mujoco/dt_0.001_implicit_clamped", &Hrp4like(), 0.001, ServoDamping::kImplicitClamped},
      {"mujoco/jvrc1_dt_0.001", &Jvrc1(), 0.001, ServoDamping::kExplicit},
      {"mujoco/jvrc1_dt_0.001_implicit_clamped", &Jvrc1(), 0.001, ServoDamping::kImplicitClamped},
  };
  for (const MujocoVariant& v : mujoco) {
    benchmark::RegisterBenchmark(v.name.c_str(), [v](benchmark::State& s) {
      MujocoDropBench(s, v.name, *v.robot, v.timestep_s, v.damping);
    })
        ->Iterations(3)  // A 3 s MuJoCo run is short: average three per repetition.
        ->Repetitions(repetitions)
        ->ReportAggregatesOnly(true)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
}

void PrintSummary() {
  const auto& samples = Repetitions();
  if (samples.empty()) return;
  std::fprintf(stderr,
               "\nmedians over repetitions (rtf: simulated s per wall s; rtf_cpu: per CPU s)\n");
  std::fprintf(stderr, "  %-34s %8s %15s %8s %8s %11s %12s %10s %10s  %s\n", "run", "rtf",
               "rtf min-max", "rtf_cpu", "steps/s", "impact [s]", "fall qd_max", "end z [m]",
               "slide [m]", "oracle");
  std::map<std::string, double> median_rtf, median_rtf_cpu;
  for (const auto& [name, runs] : samples) {
    std::vector<double> rtf, rtf_cpu, steps, impact, qd, z, slide;
    for (const Repetition& s : runs) {
      rtf.push_back(s.rtf);
      rtf_cpu.push_back(s.rtf_cpu);
      steps.push_back(s.steps_per_sim_s);
      impact.push_back(s.first_impact_s);
      qd.push_back(s.fall_qd_max);
      z.push_back(s.end_base_z);
      slide.push_back(s.slide_m);
    }
    median_rtf[name] = Median(rtf);
    median_rtf_cpu[name] = Median(rtf_cpu);
    const auto [lo, hi] = std::minmax_element(rtf.begin(), rtf.end());
    char range[40];
    std::snprintf(range, sizeof range, "%.3f-%.3f", *lo, *hi);
    std::fprintf(stderr, "  %-34s %8.3f %15s %8.3f %8.0f %11.4f %12.3g %10.3f %10.4f  %s\n",
                 name.c_str(), median_rtf[name], range, median_rtf_cpu[name], Median(steps),
                 Median(impact), Median(qd), Median(z), Median(slide),
                 ImpactLabel(Median(impact)).c_str());
  }
  const std::pair<const char*, const char*> ratios[] = {
      {"ukemi/default", "mujoco/dt_0.002"},
      {"ukemi/default", "mujoco/dt_0.001"},
      {"ukemi/default", "mujoco/dt_0.002_implicit_damping"},
      {"ukemi/default", "mujoco/dt_0.001_implicit_clamped"},
      {"ukemi/jvrc1", "mujoco/jvrc1_dt_0.001"},
      {"ukemi/jvrc1", "mujoco/jvrc1_dt_0.001_implicit_clamped"},
  };
  for (const auto& [uk, mj] : ratios) {
    const auto u = median_rtf.find(uk);
    const auto m = median_rtf.find(mj);
    if (u == median_rtf.end() || m == median_rtf.end()) continue;
    std::fprintf(stderr, "  %s / %-38s rtf ratio %.4f, rtf_cpu ratio %.4f\n", uk, mj,
                 u->second / m->second, median_rtf_cpu.at(uk) / median_rtf_cpu.at(mj));
  }
}

}  // namespace
}  // namespace ukemi::bench

int main(int argc, char** argv) {
  // Our one flag, taken out before Google Benchmark sees the rest (each benchmark sets its own
  // repetitions, which --benchmark_repetitions would not override).
  int repetitions = ukemi::bench::kDefaultRepetitions;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--repetitions=", 0) == 0) {
      repetitions = std::max(1, std::atoi(arg.c_str() + 14));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  ukemi::bench::RegisterAll(repetitions);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  ukemi::bench::PrintSummary();
  return 0;
}
