#include "engine/render/video.h"

#include <chrono>
#include <memory>

#include "engine/render/ffmpeg_pipe.h"
#include "engine/render/frame_composer.h"
#include "engine/render/frame_schedule.h"

namespace ukemi {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

RenderStatus EncodeVideo(const std::vector<RenderInputs>& runs, const VideoSpec& spec,
                         const std::string& mp4_path) {
  if (spec.width % 2 != 0 || spec.height % 2 != 0) {
    return RenderStatus::Failure(
        RenderError::kBadInput, "H.264 yuv420p needs an even width and height, got " +
                                    std::to_string(spec.width) + "x" + std::to_string(spec.height));
  }
  if (RenderStatus st = FfmpegPipe::CheckAvailable(); !st.ok()) return st;  // Before rendering.
  std::unique_ptr<FrameComposer> composer;
  RenderStatus st = FrameComposer::Create(runs, spec, &composer);
  if (!st.ok()) return st;
  std::unique_ptr<FfmpegPipe> pipe;
  st = FfmpegPipe::Start(FfmpegPipe::Format::kMp4, spec.width, spec.height, spec.fps, mp4_path,
                         &pipe);
  if (!st.ok()) return st;
  const int frames = CountFrames(composer->end_time(), spec.fps);
  Image image;
  double render_s = 0;
  int written = 0;
  for (int k = 0; k < frames; ++k) {
    const auto t0 = Clock::now();
    composer->Compose(k / spec.fps, &image);
    render_s += SecondsSince(t0);
    if (!pipe->Write(image)) break;
    ++written;
  }
  RenderStatus done = pipe->Finish();
  done.frames = done.ok() ? written : 0;
  done.render_s = render_s;
  done.encode_s = pipe->wait_s();
  done.gl_renderer = composer->renderer();
  return done;
}

}  // namespace

RenderStatus RenderVideo(const RenderInputs& in, const VideoSpec& spec,
                         const std::string& mp4_path) {
  return EncodeVideo({in}, spec, mp4_path);
}

RenderStatus RenderComparisonVideo(const std::vector<RenderInputs>& runs, const VideoSpec& spec,
                                   const std::string& mp4_path) {
  return EncodeVideo(runs, spec, mp4_path);
}

RenderStatus RenderImage(const RenderInputs& in, const VideoSpec& spec, double t, Image* image) {
  std::unique_ptr<FrameComposer> composer;
  RenderStatus st = FrameComposer::Create({in}, spec, &composer);
  if (!st.ok()) return st;
  const auto t0 = Clock::now();
  composer->Compose(t, image);
  st.render_s = SecondsSince(t0);
  st.frames = 1;
  st.gl_renderer = composer->renderer();
  return st;
}

RenderStatus RenderSnapshot(const RenderInputs& in, const VideoSpec& spec, double t,
                            const std::string& png_path) {
  if (RenderStatus st = FfmpegPipe::CheckAvailable(); !st.ok()) return st;
  Image image;
  RenderStatus rendered = RenderImage(in, spec, t, &image);
  if (!rendered.ok()) return rendered;
  std::unique_ptr<FfmpegPipe> pipe;
  RenderStatus st = FfmpegPipe::Start(FfmpegPipe::Format::kPng, spec.width, spec.height, spec.fps,
                                      png_path, &pipe);
  if (!st.ok()) return st;
  pipe->Write(image);
  st = pipe->Finish();
  st.frames = st.ok() ? 1 : 0;
  st.render_s = rendered.render_s;
  st.encode_s = pipe->wait_s();
  st.gl_renderer = rendered.gl_renderer;
  return st;
}

}  // namespace ukemi
