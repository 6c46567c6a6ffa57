// polytope_bench: the contact-force polytopes of thesis §4.1.1 (Eq. 4.6–4.8). BM_Hull: the 3-D
// convex hull (CGAL, facets merged) of 64 and 128 Gaussian points; BM_BoxImage: the box image
// (closed-form zonotope) of a random 3 × n map (n = 6, 7: 64, 128 corners) and
// BM_BoxImageCornerHull the same as the CGAL hull of all its corners, for reference;
// BM_Intersect: a 7-joint box image ∩ an 8-sided friction pyramid; BM_ContactPolytope:
// ComputeContactPolytope (limb dynamics, box image, cone) for each of hrp4like's limbs, kneeling
// just after landing (joints moving), BM_LimbDynamics: its model part alone (Eq. 4.4–4.6), and
// BM_LimbBoxImage / BM_LimbIntersect / BM_LimbCornerHull its geometric parts (the last the
// CGAL hull of the right hand's 2⁷ corners, for reference). Each
// reports the median, 90th percentile and max of the individual calls (median_us, p90_us,
// max_us) and the vertex count. Run pinned: taskset -c 1 nice bin/polytope_bench.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "controller/polytopes/limb_polytope.h"
#include "controller/polytopes/polytope.h"
#include "engine/model/robot_model.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/kneeling.h"

namespace ukemi::polytopes {
namespace {

// Times each call of `f` (returning a Polytope) and reports the order statistics.
template <typename F>
void Timed(benchmark::State& state, F&& f) {
  std::vector<double> times_us;
  double vertices = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const Polytope p = f();
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(p.vertices.data());
    times_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    vertices = p.num_vertices();
  }
  std::sort(times_us.begin(), times_us.end());
  state.counters["median_us"] = times_us[times_us.size() / 2];
  state.counters["p90_us"] = times_us[times_us.size() * 9 / 10];
  state.counters["max_us"] = times_us.back();
  state.counters["vertices"] = vertices;
}

void BM_Hull(benchmark::State& state) {
  std::mt19937 rng(1);
  std::normal_distribution<double> gauss;
  Eigen::Matrix3Xd points(3, state.range(0));
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    points.col(i) = 100.0 * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
  Timed(state, [&] { return ConvexHull(points); });
}

struct RandomBox {
  Eigen::Matrix3Xd C;
  Eigen::Vector3d d;
  Eigen::VectorXd lo, hi;
  explicit RandomBox(int n) : C(3, n), lo(n), hi(n) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int j = 0; j < n; ++j) C.col(j) = 10.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    d = Eigen::Vector3d(0.0, 0.0, 300.0);
    lo = -50.0 * Eigen::VectorXd::Ones(n);
    hi = 50.0 * Eigen::VectorXd::Ones(n);
  }
};

void BM_BoxImage(benchmark::State& state) {
  const RandomBox b(static_cast<int>(state.range(0)));
  Timed(state, [&] { return BoxImage(b.C, b.d, b.lo, b.hi); });
}

void BM_BoxImageCornerHull(benchmark::State& state) {
  const RandomBox b(static_cast<int>(state.range(0)));
  const Eigen::Matrix3Xd corners = BoxImageCorners(b.C, b.d, b.lo, b.hi);
  Timed(state, [&] { return ConvexHull(corners); });
}

void BM_Intersect(benchmark::State& state) {
  const RandomBox b(7);
  const Polytope p = BoxImage(b.C, b.d, b.lo, b.hi);
  const HRep cone = FrictionCone(Eigen::Vector3d::UnitZ(), 0.7, 8);
  Timed(state, [&] { return Intersect(p, cone); });
}

/// hrp4like kneeling just after landing, as in adaptive_qp_bench.
struct Scene {
  std::string urdf = std::string(UKEMI_SOURCE_DIR) + "/robots/hrp4like/hrp4like.urdf";
  RobotDescription robot = LoadUrdf(urdf);
  std::unique_ptr<World> world;
  Scene() {
    const test::KneelingCase kneeling = test::Hrp4likeKneeling(urdf);
    world = test::KneelingWorld(robot, kneeling, test::PostImpactVelocity(robot, kneeling));
  }
};

const Scene& TheScene() {
  static const Scene scene;
  return scene;
}

void BM_ContactPolytope(benchmark::State& state, const std::string& frame,
                        const std::vector<std::string>& joints) {
  const RobotModel& m = TheScene().world->model();
  const std::vector<int> idx = JointIndices(m, joints);
  Timed(state, [&] {
    return ComputeContactPolytope(m, frame, Eigen::Vector3d::Zero(), idx, Eigen::Vector3d::UnitZ(),
                                  0.7, 8)
        .feasible;
  });
}

// The model quantities and Eq. 4.6 alone (MassMatrix, Bias, Jacobians from Simbody).
void BM_LimbDynamics(benchmark::State& state, const std::string& frame,
                     const std::vector<std::string>& joints) {
  const RobotModel& m = TheScene().world->model();
  const std::vector<int> idx = JointIndices(m, joints);
  for (auto _ : state) {
    const LimbDynamics limb = ComputeLimbDynamics(m, frame, Eigen::Vector3d::Zero(), idx);
    benchmark::DoNotOptimize(limb.C.data());
  }
}

// The box image (Eq. 4.6–4.8) and the cone intersection of one limb, apart.
void BM_LimbBoxImage(benchmark::State& state, const std::string& frame,
                     const std::vector<std::string>& joints) {
  const RobotModel& m = TheScene().world->model();
  const ContactPolytope cp = ComputeContactPolytope(
      m, frame, Eigen::Vector3d::Zero(), JointIndices(m, joints), Eigen::Vector3d::UnitZ(), 0.7, 8);
  Timed(state, [&] { return BoxImage(cp.limb.C, cp.limb.d, cp.tau_lo, cp.tau_hi); });
}
void BM_LimbIntersect(benchmark::State& state, const std::string& frame,
                      const std::vector<std::string>& joints) {
  const RobotModel& m = TheScene().world->model();
  const ContactPolytope cp = ComputeContactPolytope(
      m, frame, Eigen::Vector3d::Zero(), JointIndices(m, joints), Eigen::Vector3d::UnitZ(), 0.7, 8);
  Timed(state, [&] { return Intersect(cp.actuation, cp.cone); });
}

void BM_LimbCornerHull(benchmark::State& state, const std::string& frame,
                       const std::vector<std::string>& joints) {
  const RobotModel& m = TheScene().world->model();
  const ContactPolytope cp = ComputeContactPolytope(
      m, frame, Eigen::Vector3d::Zero(), JointIndices(m, joints), Eigen::Vector3d::UnitZ(), 0.7, 8);
  const Eigen::Matrix3Xd corners = BoxImageCorners(cp.limb.C, cp.limb.d, cp.tau_lo, cp.tau_hi);
  Timed(state, [&] { return ConvexHull(corners); });
}

std::vector<std::string> Arm(const std::string& s) {
  return {s + "_SHOULDER_P", s + "_SHOULDER_R", s + "_SHOULDER_Y", s + "_ELBOW_P",
          s + "_WRIST_Y",    s + "_WRIST_P",    s + "_WRIST_R"};
}
std::vector<std::string> Leg(const std::string& s) {
  return {s + "_HIP_Y", s + "_HIP_R", s + "_HIP_P", s + "_KNEE_P", s + "_ANKLE_P", s + "_ANKLE_R"};
}

BENCHMARK(BM_Hull)->Arg(64)->Arg(128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoxImage)->Arg(6)->Arg(7)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoxImageCornerHull)->Arg(6)->Arg(7)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Intersect)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ContactPolytope, right_hand, std::string("R_wrist"), Arm("R"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ContactPolytope, left_hand, std::string("L_wrist"), Arm("L"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ContactPolytope, right_foot, std::string("R_sole"), Leg("R"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ContactPolytope, left_foot, std::string("L_sole"), Leg("L"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LimbDynamics, right_hand, std::string("R_wrist"), Arm("R"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LimbBoxImage, right_hand, std::string("R_wrist"), Arm("R"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LimbIntersect, right_hand, std::string("R_wrist"), Arm("R"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LimbCornerHull, right_hand, std::string("R_wrist"), Arm("R"))
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ukemi::polytopes

BENCHMARK_MAIN();
