#pragma once
// Timing QP solves in a Google Benchmark loop (qp_bench, adaptive_qp_bench): each solve's wall
// time, iterations and failures, and the counters every QP benchmark reports.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "controller/qp/qp.h"

namespace ukemi::bench {

struct SolveStats {
  std::vector<double> times_us;
  long iterations = 0, solves = 0, failures = 0;

  /// Solves `problem` with `solver`, timed, and adds it to the statistics.
  void Solve(qp::QpSolver& solver, const qp::QpProblem& problem) {
    const auto start = std::chrono::steady_clock::now();
    qp::QpResult r = solver.Solve(problem);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.x.data());
    times_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    iterations += r.iterations;
    failures += !r.ok();
    ++solves;
  }
  /// median_us, p90_us, max_us, iterations (mean per solve) and failures.
  void Report(benchmark::State& state) {
    std::sort(times_us.begin(), times_us.end());
    state.counters["median_us"] = times_us[times_us.size() / 2];
    state.counters["p90_us"] = times_us[times_us.size() * 9 / 10];
    state.counters["max_us"] = times_us.back();
    state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
    state.counters["failures"] = static_cast<double>(failures);
  }
};

/// What BENCHMARK_MAIN does, after the caller registered its benchmarks.
inline int RunBenchmarks(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace ukemi::bench
