// landing_bench: cost of the landing-point search of thesis §3.2.1 at one control tick, and of
// the one-off arm-workspace build. Run pinned: taskset -c 1 landing_bench.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "controller/landing/search.h"
#include "controller/landing/workspace.h"

namespace ukemi::landing {
namespace {

// The 5 exposed faces (top, 4 sides) of an axis-aligned box of half sizes h standing at c.
void AddBox(const Eigen::Vector3d& c_bottom, const Eigen::Vector3d& h,
            std::vector<PlanarSurface>& out) {
  const Eigen::Vector3d c = c_bottom + Eigen::Vector3d(0, 0, h.z());
  PlanarSurface top;
  top.name = "box/top";
  top.origin = c + Eigen::Vector3d(0, 0, h.z());
  top.polygon = {{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}};
  out.push_back(top);
  const Eigen::Vector3d Z = Eigen::Vector3d::UnitZ();
  for (int axis = 0; axis < 2; ++axis) {
    for (double sign : {1.0, -1.0}) {
      PlanarSurface s;
      s.name = "box/side";
      s.normal = sign * Eigen::Vector3d::Unit(axis);
      s.origin = c + h[axis] * s.normal;
      s.u = Z;
      s.v = s.normal.cross(Z);
      const double hv = h[1 - axis];
      s.polygon = {{-h.z(), -hv}, {h.z(), -hv}, {h.z(), hv}, {-h.z(), hv}};
      out.push_back(s);
    }
  }
}

// The ground plus `boxes` random boxes in a 4 m × 4 m area around the robot, or, when
// `top_only`, the ground plus `n − 1` random table tops.
std::vector<PlanarSurface> Scene(int boxes, bool top_only, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-2.0, 2.0), half(0.1, 0.5), height(0.1, 0.6);
  std::vector<PlanarSurface> s(1);
  s[0].name = "ground";
  for (int i = 0; i < boxes; ++i) {
    const Eigen::Vector3d c(pos(rng), pos(rng), 0.0), h(half(rng), half(rng), height(rng));
    if (top_only) {
      std::vector<PlanarSurface> f;
      AddBox(c, h, f);
      s.push_back(f[0]);
    } else {
      AddBox(c, h, s);
    }
  }
  return s;
}

std::vector<Eigen::Vector3d> ArmSamples(int n, unsigned seed) {
  // A crude reachable set: a ball of radius 0.55 m about the shoulder (0, 0.2, 0.35) in the
  // torso frame, the inner 0.15 m removed, as joint sampling would give.
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> p;
  p.reserve(static_cast<std::size_t>(n));
  while (static_cast<int>(p.size()) < n) {
    const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double r = 0.15 + 0.4 * std::cbrt(u(rng));
    p.push_back(Eigen::Vector3d(0, 0.2, 0.35) + r * d);
  }
  return p;
}

void BM_SearchLanding(benchmark::State& state, bool top_only, bool precomputed) {
  const int boxes = static_cast<int>(state.range(0));
  const std::vector<PlanarSurface> surfaces = Scene(boxes, top_only, 7);
  const WorkspaceResult ws = BuildArmWorkspace(ArmSamples(2000, 11));
  if (!ws.ok()) {
    state.SkipWithError(ws.message.c_str());
    return;
  }
  LandingInput in;
  in.surfaces = surfaces;
  in.pivot = {0, 0, 0};
  in.left_shoulder = {0.15, 0.2, 1.15};
  in.right_shoulder = {0.15, -0.2, 1.15};
  in.fall_direction = {1, 0.2, 0};
  in.R_W_torso = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  in.workspace = &ws.workspace;
  const auto safe = SafePolygons(surfaces, in.edge_margin);
  if (precomputed) in.safe_polygons = safe;
  int found = 0;
  for (auto _ : state) {
    const LandingResult r = SearchLanding(in);
    found += r.left.num_candidates + r.right.num_candidates;
    benchmark::DoNotOptimize(r);
  }
  state.counters["surfaces"] = static_cast<double>(surfaces.size());
  state.counters["candidates"] =
      benchmark::Counter(static_cast<double>(found), benchmark::Counter::kAvgIterations);
  state.counters["hull_planes"] = static_cast<double>(ws.workspace.front.A.rows());
}

void BM_BuildArmWorkspace(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> pts = ArmSamples(static_cast<int>(state.range(0)), 11);
  std::size_t planes = 0;
  for (auto _ : state) {
    const WorkspaceResult r = BuildArmWorkspace(pts);
    planes = static_cast<std::size_t>(r.workspace.hull.A.rows());
    benchmark::DoNotOptimize(r);
  }
  state.counters["hull_planes"] = static_cast<double>(planes);
}

// 100 random boxes' faces (5 each) + the ground = 501 surfaces; the surfaces' shrunk polygons
// computed in the call, or once beforehand (LandingInput::safe_polygons).
BENCHMARK_CAPTURE(BM_SearchLanding, box_faces, false, false)
    ->Arg(100)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SearchLanding, box_faces_precomputed, false, true)
    ->Arg(100)
    ->Unit(benchmark::kMicrosecond);
// 99 random table tops + the ground = 100 surfaces.
BENCHMARK_CAPTURE(BM_SearchLanding, tops, true, false)->Arg(99)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SearchLanding, tops_precomputed, true, true)
    ->Arg(99)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BuildArmWorkspace)->Arg(2000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ukemi::landing

BENCHMARK_MAIN();
