// Render and encode cost per frame at 1280x720 for humanoid-sized scenes: the hrp4like URDF
// (35 primitive visuals) and JVRC-1 (35 DAE meshes, ~9k triangles), animated through a 3 s
// forward fall by forward kinematics (no simulation). Target: a 3 s scene at 30 fps adds ≤ 3 s
// to a run, i.e. ≤ 33 ms per frame including the H.264 encode.
//   build/bin/render_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "engine/render/ffmpeg_pipe.h"
#include "engine/render/frame_composer.h"
#include "engine/render/frame_schedule.h"
#include "engine/render/video.h"
#include "engine/robot/urdf_loader.h"

namespace ukemi {
namespace {

constexpr double kDuration = 3.0;        // [s]
constexpr double kRecordPeriod = 0.001;  // [s]

// CPU time of this process (all threads, llvmpipe's included) or of its waited-for children.
double ProcessCpuSeconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct BenchScene {
  RobotDescription robot;
  std::vector<SurfaceSpec> surfaces;
  Recording rec;
  std::string error;
};

Pose JointMotion(const JointDescription& j, double q) {
  Pose X;
  if (j.type == JointType::kRevolute || j.type == JointType::kContinuous) {
    X.R = Eigen::AngleAxisd(q, j.axis.normalized()).toRotationMatrix();
  } else if (j.type == JointType::kPrismatic) {
    X.p = q * j.axis;
  }
  return X;
}

// The robot tips forward about its feet over 1.5 s and lies still, joints waving meanwhile.
BenchScene MakeFallScene(const std::string& urdf) {
  BenchScene s;
  try {
    s.robot = LoadUrdf(urdf);
  } catch (const std::exception& e) {
    s.error = e.what();
    return s;
  }
  SurfaceSpec ground;
  ground.name = "ground";
  SurfaceSpec mattress;
  mattress.name = "mattress";
  mattress.kind = SurfaceKind::kBox;
  mattress.size = Eigen::Vector3d(1.4, 2.0, 0.12);
  mattress.position = Eigen::Vector3d(0.95, 0, 0.06);
  mattress.rgba = Eigen::Vector4d(0.3, 0.45, 0.8, 1);
  s.surfaces = {ground, mattress};
  Recording& r = s.rec;
  for (const BodyDescription& b : s.robot.bodies) r.body_names.push_back(b.name);
  const size_t nb = s.robot.bodies.size();
  std::vector<Pose> X_WB(nb);
  for (int k = 0; k * kRecordPeriod <= kDuration + 1e-9; ++k) {
    const double t = k * kRecordPeriod;
    const double tip = std::min(1.0, t / 1.5);
    const double pitch = 1.45 * tip * tip;
    r.t.push_back(t);
    r.phase.push_back(t < 0.4 ? "standing" : t < 1.5 ? "falling" : "landed");
    for (size_t b = 0; b < nb; ++b) {
      const BodyDescription& body = s.robot.bodies[b];
      if (body.parent < 0) {
        const Eigen::Matrix3d R =
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
        X_WB[b] = Pose{R * Eigen::Vector3d(0, 0, 0.8), R};
      } else {
        const double q = 0.3 * std::sin(2 * M_PI * 0.7 * t + static_cast<double>(b));
        X_WB[b] =
            X_WB[static_cast<size_t>(body.parent)] * body.joint.X_PJ * JointMotion(body.joint, q);
      }
    }
    r.body_poses.insert(r.body_poses.end(), X_WB.begin(), X_WB.end());
    r.base.push_back(X_WB[0]);
  }
  r.complete = true;
  return s;
}

const BenchScene& Scene(int which) {
  static const BenchScene hrp4 =
      MakeFallScene(std::string(UKEMI_SOURCE_DIR) + "/robots/hrp4like/hrp4like.urdf");
  static const BenchScene jvrc =
      MakeFallScene(std::string(UKEMI_SOURCE_DIR) + "/../shared/robots/jvrc1/urdf/jvrc1.urdf");
  return which == 0 ? hrp4 : jvrc;
}

VideoSpec Spec() {
  VideoSpec spec;  // 1280x720, 30 fps, follow camera.
  spec.contact_force_arrows = false;
  return spec;
}

// Drawing + read-back + overlay of one frame (no encoding).
void BM_RenderFrame(benchmark::State& state) {
  const BenchScene& s = Scene(static_cast<int>(state.range(0)));
  if (!s.error.empty()) return state.SkipWithError(s.error.c_str());
  const std::vector<RenderInputs> runs = {{s.robot, s.surfaces, s.rec, "adaptive", "bench"}};
  std::unique_ptr<FrameComposer> composer;
  const RenderStatus st = FrameComposer::Create(runs, Spec(), &composer);
  if (!st.ok()) return state.SkipWithError(st.message.c_str());
  Image image;
  composer->Compose(0, &image);  // First draw compiles llvmpipe's shaders.
  int k = 0;
  const double cpu0 = ProcessCpuSeconds(RUSAGE_SELF);
  for (auto _ : state) {
    composer->Compose((k++ % 91) / 30.0, &image);
    benchmark::DoNotOptimize(image.pixels().data());
  }
  state.counters["cpu_ms_per_frame"] = 1e3 * (ProcessCpuSeconds(RUSAGE_SELF) - cpu0) / k;
  state.counters["triangles"] = static_cast<double>(composer->num_triangles());
  state.SetLabel(composer->renderer());
}

// H.264 encoding alone: 91 pre-rendered frames piped to ffmpeg; time per frame.
void BM_EncodeFrame(benchmark::State& state) {
  const BenchScene& s = Scene(static_cast<int>(state.range(0)));
  if (!s.error.empty()) return state.SkipWithError(s.error.c_str());
  const VideoSpec spec = Spec();
  std::vector<Image> frames(static_cast<size_t>(CountFrames(kDuration, spec.fps)));
  {
    const std::vector<RenderInputs> runs = {{s.robot, s.surfaces, s.rec, "adaptive", "bench"}};
    std::unique_ptr<FrameComposer> composer;
    const RenderStatus st = FrameComposer::Create(runs, spec, &composer);
    if (!st.ok()) return state.SkipWithError(st.message.c_str());
    for (size_t k = 0; k < frames.size(); ++k) composer->Compose(k / spec.fps, &frames[k]);
  }
  const std::string path = "/tmp/ukemi_render_bench_encode.mp4";
  const double child0 = ProcessCpuSeconds(RUSAGE_CHILDREN);
  const auto wall0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    std::unique_ptr<FfmpegPipe> pipe;
    RenderStatus st =
        FfmpegPipe::Start(FfmpegPipe::Format::kMp4, spec.width, spec.height, spec.fps, path, &pipe);
    if (!st.ok()) return state.SkipWithError(st.message.c_str());
    for (const Image& f : frames) pipe->Write(f);
    st = pipe->Finish();
    if (!st.ok()) return state.SkipWithError(st.message.c_str());
  }
  std::remove(path.c_str());
  const double n = static_cast<double>(state.iterations() * frames.size());
  state.counters["ms_per_frame"] =
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() / n;
  state.counters["ffmpeg_cpu_ms_per_frame"] =
      1e3 * (ProcessCpuSeconds(RUSAGE_CHILDREN) - child0) / n;
}

// The whole RenderVideo of the 3 s scene (context, upload, 91 frames, encode), as a run pays it.
void BM_RenderVideo3s(benchmark::State& state) {
  const BenchScene& s = Scene(static_cast<int>(state.range(0)));
  if (!s.error.empty()) return state.SkipWithError(s.error.c_str());
  const std::string path = "/tmp/ukemi_render_bench_video.mp4";
  RenderStatus st;
  const double self0 = ProcessCpuSeconds(RUSAGE_SELF), child0 = ProcessCpuSeconds(RUSAGE_CHILDREN);
  for (auto _ : state) {
    st = RenderVideo({s.robot, s.surfaces, s.rec, "adaptive", "bench"}, Spec(), path);
    if (!st.ok()) return state.SkipWithError(st.message.c_str());
  }
  std::remove(path.c_str());
  const double frames = static_cast<double>(state.iterations() * st.frames);
  state.counters["frames"] = st.frames;
  state.counters["render_cpu_ms_per_frame"] =
      1e3 * (ProcessCpuSeconds(RUSAGE_SELF) - self0) / frames;
  state.counters["ffmpeg_cpu_ms_per_frame"] =
      1e3 * (ProcessCpuSeconds(RUSAGE_CHILDREN) - child0) / frames;
  state.counters["render_ms_per_frame"] = 1e3 * st.render_s / st.frames;
  state.counters["encode_wait_ms_per_frame"] = 1e3 * st.encode_s / st.frames;
}

BENCHMARK(BM_RenderFrame)->Arg(0)->Arg(1)->ArgName("jvrc1")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeFrame)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_RenderVideo3s)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("jvrc1")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace ukemi

BENCHMARK_MAIN();
