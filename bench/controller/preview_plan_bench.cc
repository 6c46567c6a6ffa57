// One preview of thesis chapter 4 (Fig. 4.3) on hrp4like leaning on a wall inclined 10°: four
// limb polytopes, the FDQP, four LMPCs (N = 15, T = 15 ms) and the CoM trajectory, on one thread
// and on four, then each stage alone (docs/benchmarks.md). The target: ≤ 2 ms on one thread, so
// that a preview fits in one 5 ms control tick.
#include <benchmark/benchmark.h>

#include <memory>

#include "controller/preview/preview.h"
#include "engine/robot/urdf_loader.h"
#include "tests/common/wall_lean.h"

namespace ukemi {
namespace {

struct Wall {
  Wall()
      : robot(LoadUrdf(std::string(UKEMI_SOURCE_DIR) + "/robots/hrp4like/hrp4like.urdf")),
        world(test::WallLeanWorld(robot)),
        contacts(test::WallLeanContacts(world->model())) {}
  RobotDescription robot;
  std::unique_ptr<World> world;
  std::vector<preview::PreviewContact> contacts;
};

const Wall& TheWall() {
  static const Wall w;
  return w;
}

void BM_Preview(benchmark::State& state) {
  const Wall& w = TheWall();
  preview::PreviewSettings s;
  s.threads = static_cast<int>(state.range(0));
  preview::Preview p(s);
  const Eigen::Vector3d v(0.4, 0.02, -0.15), g(0, 0, -9.81);
  double polytope = 0, fdqp = 0, lmpc = 0;
  for (auto _ : state) {
    const preview::PreviewPlan plan =
        p.Plan(w.world->model(), w.contacts, w.world->model().Com(), v, g);
    if (!plan.ok) state.SkipWithError(plan.failure.c_str());
    polytope += plan.polytope_ms;
    fdqp += plan.fdqp_ms;
    lmpc += plan.lmpc_ms;
    benchmark::DoNotOptimize(plan.trajectory.positions().data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["polytopes_ms"] = polytope / n;
  state.counters["fdqp_ms"] = fdqp / n;
  state.counters["lmpcs_ms"] = lmpc / n;
}
BENCHMARK(BM_Preview)->Arg(1)->Arg(4)->ArgName("threads")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ukemi

BENCHMARK_MAIN();
