// The chapter-4 preview per backend: the FDQP (Eq. 4.17–4.23) on 4 contacts (two feet, two
// hands, mirror-symmetric random polytopes) of V = 3..32 vertices each (2·4·V + 1 variables, 6
// equalities, 4 rows), cold (the FDQP runs once per impact); and one CoM LMPC (Eq. 4.26–4.30,
// N = 15, 3 inputs, an 8-facet force polytope per step: 45 variables, 120 rows), cold and warm on
// a slowly varying initial velocity (the re-plan of §4.3). Besides Google Benchmark's mean time
// per call (build + solve), each benchmark reports the median and 90th percentile of the
// individual calls (median_us, p90_us), the median of the QP solve alone (qp_median_us), the
// mean iterations and the failures. Run pinned: taskset -c 1 nice bin/preview_bench.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "bench/common/solve_stats.h"
#include "controller/preview/force_distribution.h"
#include "controller/preview/lmpc.h"
#include "tests/common/force_sets.h"

namespace ukemi::preview {
namespace {

struct Times {
  std::vector<double> total_us, qp_us;
  long iterations = 0, calls = 0, failures = 0;

  void Report(benchmark::State& state) {
    if (total_us.empty()) return;
    std::sort(total_us.begin(), total_us.end());
    std::sort(qp_us.begin(), qp_us.end());
    state.counters["median_us"] = total_us[total_us.size() / 2];
    state.counters["p90_us"] = total_us[total_us.size() * 9 / 10];
    state.counters["qp_median_us"] = qp_us[qp_us.size() / 2];
    state.counters["iterations"] = static_cast<double>(iterations) / calls;
    state.counters["failures"] = static_cast<double>(failures);
  }
};

FdqpInput FdqpCase(int vertices) {
  std::mt19937 rng(5);
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();
  FdqpInput in;
  in.mass = 40;
  in.velocity = Eigen::Vector3d(1.0, 0, -0.4);
  const Eigen::Matrix3Xd rf = test::BoxPoints({-150, -120, 50}, {150, 180, 800}, vertices, rng);
  const Eigen::Matrix3Xd rh = test::BoxPoints({-400, -60, -100}, {50, 90, 100}, vertices, rng);
  in.contacts = {{"lh", mirror * rh}, {"rh", rh}, {"lf", mirror * rf}, {"rf", rf}};
  return in;
}

void RunFdqp(benchmark::State& state, const std::string& backend, int vertices) {
  const FdqpInput in = FdqpCase(vertices);
  auto solver = qp::MakeQpSolver(backend);
  Times t;
  for (auto _ : state) {
    solver->Reset();
    const auto start = std::chrono::steady_clock::now();
    const FdqpResult r = SolveFdqp(in, {}, *solver);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.k);
    t.total_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    t.qp_us.push_back(1e3 * r.solve_time_ms);
    t.iterations += r.iterations;
    t.failures += !r.ok();
    ++t.calls;
  }
  t.Report(state);
}

// |F_x| + |F_y| + |F_z − 400| ≤ 400 (8 facets), the sequence of initial states.
std::vector<Lmpc> LmpcSequence() {
  Eigen::MatrixXd G;
  Eigen::VectorXd h;
  test::Octahedron(400, G, h);
  std::vector<Lmpc> seq;
  for (int k = 0; k < 50; ++k) {
    Eigen::Matrix<double, 6, 1> x0;
    x0 << 0, 0, 0.8, Eigen::Vector3d(1.0, 0.3, -0.6) * (1 - 0.004 * k);
    seq.push_back(MakeCenterOfMassLmpc(40, Eigen::Vector3d(0, 0, -9.81), 0.015, x0, 15, G, h));
  }
  return seq;
}

void RunLmpc(benchmark::State& state, const std::string& backend, bool warm) {
  static const std::vector<Lmpc> seq = LmpcSequence();
  auto solver = qp::MakeQpSolver(backend);
  Times t;
  size_t i = 0;
  int direction = 1;
  for (auto _ : state) {
    if (!warm) solver->Reset();
    const auto start = std::chrono::steady_clock::now();
    const LmpcResult r = seq[i].Solve(*solver);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.U.data());
    t.total_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    t.qp_us.push_back(1e3 * r.solve_time_ms);
    t.iterations += r.iterations;
    t.failures += !r.ok();
    ++t.calls;
    if ((direction > 0 && i + 1 == seq.size()) || (direction < 0 && i == 0)) direction = -direction;
    i += direction;
  }
  t.Report(state);
}

}  // namespace
}  // namespace ukemi::preview

int main(int argc, char** argv) {
  using namespace ukemi;
  for (const std::string& backend : qp::QpBackends()) {
    for (int v : {3, 4, 8, 16, 32}) {
      benchmark::RegisterBenchmark(
          ("fdqp/" + backend + "/4x" + std::to_string(v) + "_vertices").c_str(),
          [backend, v](benchmark::State& s) { preview::RunFdqp(s, backend, v); })
          ->Unit(benchmark::kMicrosecond);
    }
    for (bool warm : {false, true}) {
      benchmark::RegisterBenchmark(
          ("lmpc/" + backend + "/N15_m3_rows120/" + (warm ? "warm" : "cold")).c_str(),
          [backend, warm](benchmark::State& s) { preview::RunLmpc(s, backend, warm); })
          ->Unit(benchmark::kMicrosecond);
    }
  }
  return ukemi::bench::RunBenchmarks(argc, argv);
}
