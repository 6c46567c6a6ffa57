#pragma once
// Encodes frames with the packaged `ffmpeg` tool: raw rgb24 frames go to its stdin; it writes a
// temporary file beside the destination, renamed over it only when ffmpeg succeeded, so the
// destination is either complete or untouched.
#include <memory>
#include <string>

#include "engine/render/render_status.h"
#include "image/image.h"

namespace ukemi {

class FfmpegPipe {
 public:
  enum class Format {
    kMp4,  ///< H.264 (libx264), yuv420p, MP4 container; width and height must be even.
    kPng,  ///< One PNG image (the first frame written).
  };
  /// Environment variable naming the ffmpeg executable to use instead of `ffmpeg` on PATH.
  static constexpr const char* kFfmpegEnv = "UKEMI_FFMPEG";

  /// The ffmpeg executable: $UKEMI_FFMPEG if set, else the first `ffmpeg` on PATH; empty if
  /// there is none (or it is not executable).
  static std::string FindFfmpeg();

  /// Ok if FindFfmpeg() finds ffmpeg; otherwise kNoFfmpeg with how to install it.
  static RenderStatus CheckAvailable();

  /// Starts ffmpeg for width × height frames at `fps` (frames per second of the output).
  /// Fails with kNoFfmpeg (and how to install it) or kEncodeFailed.
  static RenderStatus Start(Format format, int width, int height, double fps,
                            const std::string& path, std::unique_ptr<FfmpegPipe>* out);

  ~FfmpegPipe();  ///< Without Finish(): stops ffmpeg and removes the temporary file.
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  /// Sends one frame (same size as Start's). False if ffmpeg has stopped reading.
  bool Write(const Image& frame);
  /// Closes the input, waits for ffmpeg, and renames the result into place. On failure the
  /// message quotes ffmpeg's own error output.
  RenderStatus Finish();
  /// Seconds spent blocked on ffmpeg so far (writes and the final wait).
  double wait_s() const { return wait_s_; }

 private:
  FfmpegPipe() = default;
  void Abort();
  std::string ReadLog() const;

  int fd_ = -1;  // Our end of the socket ffmpeg reads its stdin from.
  int pid_ = -1;
  std::string path_, temp_path_, log_path_;
  double wait_s_ = 0;
  bool write_failed_ = false;
};

}  // namespace ukemi
