// Measurements behind docs/engine.md, printed as Markdown tables (not timing: see engine_bench).
//   engine_study stiff-drop   the 1 m drop under `none` with the robot's effort limits and with
//                             them ×3, ukemi beside MuJoCo (same model, armature, saturated
//                             servo law with implicit damping): waist height, travel, tilt and
//                             knee angle at 0.5/1.0/1.5 s, joint-limit hits, time saturated.
//   engine_study accuracy     the metrics users read (IMU peak, max contact force, first
//                             impact, joint-limit hits) of reference scenes with the default
//                             integrator settings against RK-Merson at accuracy 1e-6.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "bench/engine/drop_scenario.h"
#include "bench/engine/mujoco_drop.h"
#include "dsl/parse.h"
#include "engine/world/world.h"
#include "expect/metrics.h"

namespace ukemi::bench {
namespace {

const std::vector<double> kProbeTimes = {0.5, 1.0, 1.5};

/// What the stiff-drop table shows for one run.
struct DropOutcome {
  std::vector<Eigen::Vector3d> base_p;  ///< At each probe time.
  std::vector<double> tilt_deg, knee_deg;
  Eigen::Vector3d start_p = Eigen::Vector3d::Zero();
  std::vector<std::string> limit_hits;
  std::vector<std::pair<double, std::string>> saturated;  ///< (seconds, joint), longest first.
};

double TiltDeg(const Eigen::Matrix3d& R) {
  return std::acos(std::clamp(R(2, 2), -1.0, 1.0)) * 180 / M_PI;
}

DropOutcome UkemiDrop(const BenchRobot& robot, double effort_scale, const std::string& knee) {
  WorldSpec spec = DropSpec(robot, SimulationSettings{});
  spec.robot.effort_scale = effort_scale;
  spec.sim.duration_s = kProbeTimes.back() + 0.01;
  World world(robot.robot, spec);
  const Recording rec = world.Run(nullptr);
  DropOutcome out;
  if (!rec.complete) std::fprintf(stderr, "ukemi run failed: %s\n", rec.failure.c_str());
  const auto knee_it = std::find(rec.joint_names.begin(), rec.joint_names.end(), knee);
  const size_t knee_j = static_cast<size_t>(knee_it - rec.joint_names.begin());
  out.start_p = rec.base.front().p;
  for (double t : kProbeTimes) {
    size_t k = 0;
    while (k + 1 < rec.num_samples() && rec.t[k] < t - 1e-9) ++k;
    out.base_p.push_back(rec.base[k].p);
    out.tilt_deg.push_back(TiltDeg(rec.base[k].R));
    out.knee_deg.push_back(rec.Joint(rec.q, k, knee_j) * 180 / M_PI);
  }
  for (const StopHit& h : rec.stop_hits)
    if (std::find(out.limit_hits.begin(), out.limit_hits.end(), h.joint) == out.limit_hits.end())
      out.limit_hits.push_back(h.joint);
  const double dt = rec.num_samples() > 1 ? rec.t[1] - rec.t[0] : 0;
  for (size_t j = 0; j < rec.nj(); ++j) {
    double s = 0;
    for (size_t k = 0; k < rec.num_samples(); ++k)
      if (rec.joint_effort[j] > 0 && std::abs(rec.Joint(rec.tau, k, j)) >= rec.joint_effort[j] * (1 - 1e-9))
        s += dt;
    if (s > 0) out.saturated.push_back({s, rec.joint_names[j]});
  }
  std::sort(out.saturated.rbegin(), out.saturated.rend());
  return out;
}

DropOutcome MujocoDropOutcome(const BenchRobot& robot, double effort_scale, const std::string& knee) {
  MujocoDrop drop(robot.robot, robot.posture, kDropHeight, 0.001, ServoDamping::kImplicitClamped,
                  effort_scale);
  std::vector<double> probes = {0.0};
  probes.insert(probes.end(), kProbeTimes.begin(), kProbeTimes.end());
  const MujocoRunResult r = drop.Run(kProbeTimes.back() + 0.01, probes);
  DropOutcome out;
  const std::vector<std::string> names = robot.robot.JointNames();
  const size_t knee_j = static_cast<size_t>(std::find(names.begin(), names.end(), knee) - names.begin());
  out.start_p = r.probes.front().base_p;
  for (size_t i = 1; i < r.probes.size(); ++i) {
    out.base_p.push_back(r.probes[i].base_p);
    out.tilt_deg.push_back(r.probes[i].tilt_rad * 180 / M_PI);
    out.knee_deg.push_back(r.probes[i].q[knee_j] * 180 / M_PI);
  }
  for (size_t j = 0; j < names.size(); ++j) {
    if (r.hit_limit[j]) out.limit_hits.push_back(names[j]);
    if (r.saturated_s[j] > 0) out.saturated.push_back({r.saturated_s[j], names[j]});
  }
  std::sort(out.saturated.rbegin(), out.saturated.rend());
  return out;
}

std::string Join(const std::vector<std::string>& v) {
  if (v.empty()) return "none";
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

void StiffDrop() {
  std::printf("| robot | effort | simulator | t [s] | waist z [m] | travel [m] | tilt [deg] | knee [deg] |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  std::vector<std::pair<std::string, DropOutcome>> runs;
  for (const BenchRobot* robot : {&Hrp4like(), &Jvrc1()}) {
    const std::string knee = robot == &Hrp4like() ? "R_KNEE_P" : "R_KNEE";
    for (double scale : {1.0, 3.0}) {
      const DropOutcome outcomes[2] = {UkemiDrop(*robot, scale, knee),
                                       MujocoDropOutcome(*robot, scale, knee)};
      for (int sim = 0; sim < 2; ++sim) {
        const DropOutcome& o = outcomes[sim];
        const std::string label = robot->key + " ×" + std::to_string(static_cast<int>(scale)) +
                                  (sim == 0 ? " ukemi" : " MuJoCo");
        runs.push_back({label, o});
        for (size_t i = 0; i < kProbeTimes.size(); ++i)
          std::printf("| %s | ×%.0f | %s | %.1f | %.3f | %.3f | %.1f | %.1f |\n", robot->key.c_str(),
                      scale, sim == 0 ? "ukemi" : "MuJoCo", kProbeTimes[i], o.base_p[i].z(),
                      (o.base_p[i] - o.start_p).head<2>().norm(), o.tilt_deg[i], o.knee_deg[i]);
      }
    }
  }
  std::printf("\n| run | joint-limit hits | time saturated (longest 6) |\n|---|---|---|\n");
  for (const auto& [label, o] : runs) {
    std::string sat;
    for (size_t i = 0; i < std::min<size_t>(6, o.saturated.size()); ++i) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%s %.3f s", i ? ", " : "", o.saturated[i].second.c_str(),
                    o.saturated[i].first);
      sat += buf;
    }
    std::printf("| %s | %s | %s |\n", label.c_str(), Join(o.limit_hits).c_str(),
                sat.empty() ? "none" : sat.c_str());
  }
}

/// The metrics the accuracy table compares.
struct SceneMetrics {
  double imu_peak = 0, max_contact_force = 0, first_impact = -1;
  int limit_hits = 0;
  long long steps = 0;
  double wall_s = 0;
};

SceneMetrics RunScene(const std::string& path, const std::vector<std::pair<std::string, std::string>>& sets) {
  ParseOptions options;
  options.overrides = sets;
  options.search_dirs = {UKEMI_BENCH_SOURCE_DIR "/robots", UKEMI_BENCH_SHARED_DIR "/robots"};
  DiagnosticList diags;
  std::optional<Scenario> scenario = ParseScenarioFile(path, options, diags);
  std::optional<RobotDescription> robot;
  if (scenario) robot = ResolveScenario(*scenario, diags);
  if (!robot) {
    std::fprintf(stderr, "%s", diags.Format().c_str());
    return {};
  }
  World world(*robot, scenario->world);
  const Recording rec = world.Run(nullptr);
  if (!rec.complete) std::fprintf(stderr, "%s: %s\n", path.c_str(), rec.failure.c_str());
  const Metrics m = ComputeMetrics(rec);
  SceneMetrics out;
  out.imu_peak = m.imu_peak_mps2.value_or(0);
  out.first_impact = m.first_impact_s.value_or(-1);
  out.limit_hits = m.joint_limit_hits;
  out.steps = rec.integrator_steps;
  out.wall_s = rec.wall_time_s;
  for (double f : rec.contact_normal_force) out.max_contact_force = std::max(out.max_contact_force, f);
  return out;
}

/// `candidate`: --set overrides tried against the reference (none: the scenes' own settings).
void Accuracy(const std::vector<std::pair<std::string, std::string>>& candidate) {
  std::printf("| scene | settings | IMU peak [m/s²] | max contact force [N] | first impact [s] | "
              "limit hits | steps | wall [s] |\n|---|---|---|---|---|---|---|---|\n");
  for (const char* scene : {"drop_1m", "front_fall", "front_fall_mattress"}) {
    const std::string path = std::string(UKEMI_BENCH_SOURCE_DIR "/scenes/") + scene + ".fall";
    const SceneMetrics ref = RunScene(path, {{"simulate.integrator", "rk_merson"}, {"simulate.accuracy", "1e-6"}});
    const SceneMetrics def = RunScene(path, candidate);
    auto rel = [](double a, double b) { return b != 0 ? 100 * (a - b) / b : 0.0; };
    std::printf("| %s | RK-Merson 1e-6 | %.1f | %.0f | %.4f | %d | %lld | %.1f |\n", scene, ref.imu_peak,
                ref.max_contact_force, ref.first_impact, ref.limit_hits, ref.steps, ref.wall_s);
    std::string label = candidate.empty() ? "defaults" : "";
    for (const auto& [k, v] : candidate) label += (label.empty() ? "" : " ") + k + "=" + v;
    std::printf("| %s | %s | %.1f (%+.1f %%) | %.0f (%+.1f %%) | %.4f (%+.1f %%) | %d | %lld | %.2f |\n",
                scene, label.c_str(), def.imu_peak, rel(def.imu_peak, ref.imu_peak), def.max_contact_force,
                rel(def.max_contact_force, ref.max_contact_force), def.first_impact,
                rel(def.first_impact, ref.first_impact), def.limit_hits, def.steps, def.wall_s);
  }
}

}  // namespace
}  // namespace ukemi::bench

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "stiff-drop") {
    ukemi::bench::StiffDrop();
  } else if (what == "accuracy") {
    std::vector<std::pair<std::string, std::string>> candidate;
    for (int i = 2; i < argc; ++i) {
      const std::string kv = argv[i];
      const size_t eq = kv.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "expected KEY=VALUE, got '%s'\n", argv[i]);
        return 2;
      }
      candidate.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    }
    ukemi::bench::Accuracy(candidate);
  } else {
    std::fprintf(stderr, "usage: engine_study stiff-drop | accuracy [KEY=VALUE ...]\n");
    return 2;
  }
  return 0;
}
