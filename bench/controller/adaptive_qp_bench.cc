// adaptive_qp_bench: the post-impact adaptive-gain QP (thesis §3.3.2, Eq. 3.25–3.26) on hrp4like
// kneeling just after landing on 4 contacts (both knees, two points each; both hands), joints
// still moving (up to 1.5 rad/s, the landing points at rest), the chains to the root selected
// (24 of 30 joints): X = (q̈, λ, K, B) has 36 + 24 + 48 = 108 variables. Per backend, cold (no
// warm start): Google Benchmark's mean, and the median, 90th percentile and max of the
// individual solve times (median_us, p90_us, max_us), the mean iterations, failures. BM_Build:
// the cost of AdaptiveQp::Build (model quantities, tasks, rows). Run pinned:
// taskset -c 1 nice bin/adaptive_qp_bench.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "bench/common/solve_stats.h"
#include "controller/gains/adaptive_qp.h"
#include "controller/qp/qp.h"
#include "engine/model/robot_model.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/kneeling.h"

namespace ukemi::gains {
namespace {

/// The post-impact state, the tasks and the problem, built once.
struct Scene {
  std::string urdf = std::string(UKEMI_SOURCE_DIR) + "/robots/hrp4like/hrp4like.urdf";
  RobotDescription robot = LoadUrdf(urdf);
  std::unique_ptr<World> world;
  std::unique_ptr<tasks::PostureTask> posture;
  std::unique_ptr<tasks::ComTask> com;
  std::vector<wbc::SupportContact> contacts;
  std::vector<int> selected;
  Eigen::VectorXd q_ref, qd_ref;
  AdaptiveProblem problem;

  Scene() {
    const test::KneelingCase kneeling = test::Hrp4likeKneeling(urdf);
    world = test::KneelingWorld(robot, kneeling, test::PostImpactVelocity(robot, kneeling));
    const RobotModel& m = world->model();
    std::vector<std::string> frames;
    for (const char* f : {"R_shank", "L_shank", "R_wrist", "L_wrist"}) {
      wbc::SupportContact sc;
      sc.frame = f;
      for (const auto& [pf, p] : test::KneelingPoints(kneeling))
        if (pf == f) sc.points_W.push_back(m.PointPosition(pf, p));
      contacts.push_back(sc);
      frames.push_back(f);
    }
    selected = SelectImpactJoints(m, frames);
    q_ref = m.joint_q() - 0.02 * m.joint_qd();
    qd_ref = Eigen::VectorXd::Zero(m.num_joints());
    posture = std::make_unique<tasks::PostureTask>(m, q_ref);
    posture->weight = 100;
    posture->stiffness = 100;
    com = std::make_unique<tasks::ComTask>(m.Com());
    com->weight = 10;
    problem = Build();
  }

  AdaptiveProblem Build() const {
    return AdaptiveQp(AdaptiveQpSettings{})
        .Build(world->model(), {posture.get(), com.get()}, contacts, selected, q_ref, qd_ref);
  }
};

const Scene& TheScene() {
  static const Scene scene;
  return scene;
}

void BM_Solve(benchmark::State& state, const std::string& backend) {
  const qp::QpProblem& p = TheScene().problem.qp;
  auto solver = qp::MakeQpSolver(backend);
  bench::SolveStats stats;
  for (auto _ : state) {
    solver->Reset();
    stats.Solve(*solver, p);
  }
  stats.Report(state);
  state.counters["variables"] = p.num_variables();
}

void BM_Build(benchmark::State& state) {
  const Scene& scene = TheScene();
  for (auto _ : state) {
    AdaptiveProblem p = scene.Build();
    benchmark::DoNotOptimize(p.qp.H.data());
  }
}

BENCHMARK_CAPTURE(BM_Solve, goldfarb_idnani, std::string("goldfarb_idnani"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Solve, alglib, std::string("alglib"))->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Build)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ukemi::gains

BENCHMARK_MAIN();
