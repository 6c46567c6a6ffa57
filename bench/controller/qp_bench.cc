// QP backends, cold and warm, on random problems of the controller's shape (90 variables,
// 20 equalities, 62 two-sided inequalities, bounds) and on the dumped problems in
// tests/controller/qp/data. Besides Google Benchmark's mean time per solve, each benchmark
// reports the median and 90th percentile of the individual solve times (median_us, p90_us) and
// the mean active-set iterations. Run pinned: taskset -c 1 nice bin/qp_bench.
//
// Both on the same slowly varying sequence of 50 problems (g and the sides move by 1e-3 per
// solve, back and forth), the way the controller's QP changes from one 5 ms tick to the next:
// cold: Reset() before each solve; warm: from the previous solve's active set.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/common/solve_stats.h"
#include "controller/qp/qp.h"
#include "controller/qp/qp_io.h"
#include "tests/controller/qp/qp_fixtures.h"

namespace ukemi::qp {
namespace {

void Run(benchmark::State& state, const std::string& backend,
         const std::vector<QpProblem>& problems, bool warm) {
  auto solver = MakeQpSolver(backend);
  bench::SolveStats stats;
  size_t i = 0;
  // Back and forth through the sequence, so that consecutive problems stay close.
  int direction = 1;
  for (auto _ : state) {
    if (!warm) solver->Reset();
    stats.Solve(*solver, problems[i]);
    if (problems.size() > 1) {
      if ((direction > 0 && i + 1 == problems.size()) || (direction < 0 && i == 0)) {
        direction = -direction;
      }
      i += direction;
    }
  }
  stats.Report(state);
}

std::vector<QpProblem> ControllerShapeSequence(const testing::RandomShape& shape, bool change_h) {
  const QpProblem base = testing::RandomProblem(shape, 1);
  std::vector<QpProblem> p;
  for (int k = 0; k < 50; ++k) p.push_back(testing::Perturbed(base, 1e-3 * k, 101, change_h));
  return p;
}

}  // namespace
}  // namespace ukemi::qp

int main(int argc, char** argv) {
  using namespace ukemi::qp;
  // typical: ~12 of the 62 rows active at the optimum (the controller's case: a few friction
  // cones and limits); tight: the stress fixture of the tests, ~65 rows and bounds active.
  struct Set {
    std::string name;
    std::vector<QpProblem> problems;
  };
  // "_H": H changes from one problem to the next as well (the whole-body QP), so the warm
  // solver cannot reuse its factorization; without it only g and the sides change (an LMPC).
  static const std::vector<Set> sets = {
      {"n90_eq20_in62_typical_H", ControllerShapeSequence(testing::RandomShape::Typical(), true)},
      {"n90_eq20_in62_typical", ControllerShapeSequence(testing::RandomShape::Typical(), false)},
      {"n90_eq20_in62_tight_H", ControllerShapeSequence({}, true)},
      {"n90_eq20_in62_tight", ControllerShapeSequence({}, false)},
  };
  for (const Set& set : sets) {
    for (const std::string& backend : QpBackends()) {
      const Set* p = &set;
      benchmark::RegisterBenchmark(
          ("qp/" + backend + "/" + set.name + "/cold").c_str(),
          [backend, p](benchmark::State& s) { Run(s, backend, p->problems, false); })
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(
          ("qp/" + backend + "/" + set.name + "/warm").c_str(),
          [backend, p](benchmark::State& s) { Run(s, backend, p->problems, true); })
          ->Unit(benchmark::kMicrosecond);
    }
  }
  // Dumped problems, each on its own: cold, and warm (the same problem again: the warm start's
  // best case, an upper bound on what consecutive ticks gain).
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(UKEMI_QP_DATA_DIR, ec)) {
    if (e.path().extension() == ".qp") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  static std::vector<std::vector<QpProblem>> dumped;
  dumped.reserve(files.size());
  for (const auto& f : files) {
    std::string error;
    auto p = ReadQpProblem(f.string(), &error);
    if (!p) {
      std::fprintf(stderr, "skipping %s\n", error.c_str());
      continue;
    }
    dumped.push_back({std::move(*p)});
    for (const std::string& backend : QpBackends()) {
      const std::vector<QpProblem>* one = &dumped.back();
      benchmark::RegisterBenchmark(
          ("qp/" + backend + "/" + f.stem().string() + "/cold").c_str(),
          [backend, one](benchmark::State& s) { Run(s, backend, *one, false); })
          ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(
          ("qp/" + backend + "/" + f.stem().string() + "/warm").c_str(),
          [backend, one](benchmark::State& s) { Run(s, backend, *one, true); })
          ->Unit(benchmark::kMicrosecond);
    }
  }
  return ukemi::bench::RunBenchmarks(argc, argv);
}
