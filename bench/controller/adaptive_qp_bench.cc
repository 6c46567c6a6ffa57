// adaptive_qp_bench: the post-impact adaptive-gain QP (thesis §3.3.2, Eq. 3.25–3.26) on hrp4like
// kneeling just after landing on 4 contacts (both knees, two points each; both hands), joints
// still moving (up to 1.5 rad/s, the landing points at rest), the chains to the root selected
// (24 of 30 joints): X = (q̈, λ, K, B) has 36 + 24 + 48 = 108 variables. Per backend, cold (no
// warm start): Google Benchmark's mean, and the median, 90th percentile and max of the
// individual solve times (median_us, p90_us, max_us), the mean iterations, failures. BM_Build:
// the cost of AdaptiveQp::Build (model quantities, tasks, rows). Run pinned:
// taskset -c 1 nice bin/adaptive_qp_bench.
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "controller/gains/adaptive_qp.h"
#include "controller/qp/qp.h"
#include "engine/model/robot_model.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"

namespace ukemi::gains {
namespace {

const std::vector<std::pair<std::string, Eigen::Vector3d>>& LandingPoints() {
  static const std::vector<std::pair<std::string, Eigen::Vector3d>> points = {
      {"R_shank", {0.06, 0.03, -0.05}}, {"R_shank", {0.06, -0.03, -0.05}},
      {"L_shank", {0.06, 0.03, -0.05}}, {"L_shank", {0.06, -0.03, -0.05}},
      {"R_wrist", {0, 0, 0}},           {"L_wrist", {0, 0, 0}}};
  return points;
}

std::unique_ptr<World> Kneeling(const RobotDescription& robot, const Eigen::VectorXd& v) {
  const std::map<std::string, double> posture = {
      {"R_HIP_P", -1.2},   {"L_HIP_P", -1.2},      {"R_KNEE_P", 1.4},
      {"L_KNEE_P", 1.4},   {"R_SHOULDER_P", -1.2}, {"L_SHOULDER_P", -1.2},
      {"R_ELBOW_P", -0.4}, {"L_ELBOW_P", -0.4},    {"CHEST_P", 0.3}};
  WorldSpec spec;
  spec.robot.ground_clearance.reset();
  spec.robot.base_position = Eigen::Vector3d(0, 0, 0.6);
  spec.robot.base_rpy = Eigen::Vector3d(0.05, 0.7, 0.1);
  int j = 0;
  for (const auto& b : robot.bodies) {
    if (b.joint.type != JointType::kRevolute) continue;
    auto it = posture.find(b.joint.name);
    double q = it == posture.end() ? 0.0 : it->second;
    if (b.joint.has_limits) q = std::clamp(q, b.joint.lower + 0.05, b.joint.upper - 0.05);
    spec.robot.posture[b.joint.name] = q;
    if (v.size() > 0) spec.robot.joint_velocity[b.joint.name] = v(6 + j);
    ++j;
  }
  if (v.size() > 0) {
    spec.robot.base_angular_velocity = v.head<3>();
    spec.robot.base_linear_velocity = v.segment<3>(3);
  }
  return std::make_unique<World>(robot, spec);
}

/// The post-impact state, the tasks and the problem, built once.
struct Scene {
  RobotDescription robot =
      LoadUrdf(std::string(UKEMI_SOURCE_DIR) + "/robots/hrp4like/hrp4like.urdf");
  std::unique_ptr<World> world;
  std::unique_ptr<tasks::PostureTask> posture;
  std::unique_ptr<tasks::ComTask> com;
  std::vector<wbc::SupportContact> contacts;
  std::vector<int> selected;
  Eigen::VectorXd q_ref, qd_ref;
  AdaptiveProblem problem;

  Scene() {
    auto rest = Kneeling(robot, {});
    const RobotModel& m0 = rest->model();
    Eigen::MatrixXd Jc(3 * static_cast<int>(LandingPoints().size()), m0.nv());
    int r = 0;
    for (const auto& [frame, p] : LandingPoints()) {
      Jc.middleRows(r, 3) = m0.PointJacobian(frame, p);
      r += 3;
    }
    const Eigen::MatrixXd N = Eigen::FullPivLU<Eigen::MatrixXd>(Jc).kernel();
    std::mt19937 rng(11);
    std::normal_distribution<double> gauss;
    Eigen::VectorXd z(N.cols());
    for (int i = 0; i < z.size(); ++i) z(i) = gauss(rng);
    Eigen::VectorXd v = N * z;
    v *= 1.5 / v.tail(m0.num_joints()).cwiseAbs().maxCoeff();
    world = Kneeling(robot, v);
    const RobotModel& m = world->model();
    std::vector<std::string> frames;
    for (const char* f : {"R_shank", "L_shank", "R_wrist", "L_wrist"}) {
      wbc::SupportContact sc;
      sc.frame = f;
      for (const auto& [pf, p] : LandingPoints())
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
  std::vector<double> times_us;
  long iterations = 0, solves = 0, failures = 0;
  for (auto _ : state) {
    solver->Reset();
    const auto start = std::chrono::steady_clock::now();
    qp::QpResult r = solver->Solve(p);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.x.data());
    times_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    iterations += r.iterations;
    failures += !r.ok();
    ++solves;
  }
  std::sort(times_us.begin(), times_us.end());
  state.counters["median_us"] = times_us[times_us.size() / 2];
  state.counters["p90_us"] = times_us[times_us.size() * 9 / 10];
  state.counters["max_us"] = times_us.back();
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["failures"] = static_cast<double>(failures);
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
